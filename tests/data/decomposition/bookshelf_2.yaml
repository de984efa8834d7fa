# Cage version of the paper design 'bookshelf_2' (tests/decomposition fixtures): one box per board.
# Boards as in configs/designs/specs/bookshelf_2.yaml; features (reliefs, rounded corners) dropped.
units: mm
cages:
  - { name: L1_bottom, box: [[0, 0, 0], [980, 300, 20]] }
  - { name: L2_top, box: [[0, 0, 500], [980, 300, 520]] }
  - { name: M1_upright_left, box: [[0, 0, 20], [20, 300, 500]] }
  - { name: M2_upright_a, box: [[320, 0, 20], [340, 300, 500]] }
  - { name: M3_upright_b, box: [[640, 0, 20], [660, 300, 500]] }
  - { name: M4_upright_right, box: [[960, 0, 20], [980, 300, 500]] }
  - { name: S1_shelf_left, box: [[20, 0, 250], [320, 300, 270]] }
  - { name: S2_shelf_right, box: [[660, 0, 250], [960, 300, 270]] }
