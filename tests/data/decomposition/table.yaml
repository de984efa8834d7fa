# Cage version of the paper design 'table' (tests/decomposition fixtures): one box per board.
# Boards as in configs/designs/specs/table.yaml; features (reliefs, rounded corners) dropped.
units: mm
cages:
  - { name: top, box: [[0, 0, 695], [900, 600, 720]] }
  - { name: leg_front_left, box: [[50, 50, 0], [90, 90, 695]] }
  - { name: leg_front_right, box: [[810, 50, 0], [850, 90, 695]] }
  - { name: leg_back_left, box: [[50, 510, 0], [90, 550, 695]] }
  - { name: leg_back_right, box: [[810, 510, 0], [850, 550, 695]] }
  - { name: batten, box: [[430, 90, 655], [470, 510, 695]] }
