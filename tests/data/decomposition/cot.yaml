# Cage version of the paper design 'cot' (tests/decomposition fixtures): one box per board.
# Boards as in configs/designs/specs/cot.yaml; features (reliefs, rounded corners) dropped.
units: mm
cages:
  - { name: end_left, box: [[0, 0, 0], [25, 650, 700]] }
  - { name: end_right, box: [[1825, 0, 0], [1850, 650, 700]] }
  - { name: platform_a, box: [[25, 0, 300], [925, 650, 325]] }
  - { name: platform_b, box: [[925, 0, 300], [1825, 650, 325]] }
  - { name: guard, box: [[500, 0, 325], [1350, 25, 650]] }
