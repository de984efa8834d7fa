# Cage version of the paper design 'bed' (tests/decomposition fixtures): one box per board.
# Boards as in configs/designs/specs/bed.yaml; features (reliefs, rounded corners) dropped.
units: mm
cages:
  - { name: headboard, box: [[0, 0, 0], [25, 900, 900]] }
  - { name: footboard, box: [[1975, 0, 0], [2000, 900, 450]] }
  - { name: rail_left, box: [[25, 0, 175], [1975, 25, 325]] }
  - { name: rail_right, box: [[25, 875, 175], [1975, 900, 325]] }
  - { name: platform_head, box: [[25, 0, 325], [675, 900, 350]] }
  - { name: platform_middle, box: [[675, 0, 325], [1325, 900, 350]] }
  - { name: platform_foot, box: [[1325, 0, 325], [1975, 900, 350]] }
  - { name: center_support, box: [[988, 25, 0], [1013, 875, 325]] }
