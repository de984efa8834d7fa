# Cage version of the paper design 'chair_1' (tests/decomposition fixtures): one box per board.
# Boards as in configs/designs/specs/chair_1.yaml; features (reliefs, rounded corners) dropped.
units: mm
cages:
  - { name: side_left, box: [[0, 0, 0], [20, 400, 420]] }
  - { name: side_right, box: [[440, 0, 0], [460, 400, 420]] }
  - { name: seat, box: [[20, 0, 400], [440, 400, 420]] }
  - { name: back, box: [[20, 380, 420], [440, 400, 820]] }
  - { name: apron, box: [[20, 0, 300], [440, 20, 400]] }
