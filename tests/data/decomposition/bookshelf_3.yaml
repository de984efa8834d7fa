# Cage version of the paper design 'bookshelf_3' (tests/decomposition fixtures): one box per board.
# Boards as in configs/designs/specs/bookshelf_3.yaml; features (reliefs, rounded corners) dropped.
units: mm
cages:
  - { name: L1_bottom, box: [[0, 0, 0], [980, 300, 20]] }
  - { name: M1_end_left, box: [[0, 0, 20], [20, 300, 500]] }
  - { name: M2_end_right, box: [[960, 0, 20], [980, 300, 500]] }
  - { name: L2_middle, box: [[0, 0, 500], [980, 300, 520]] }
  - { name: M3_tower_left, box: [[0, 0, 520], [20, 300, 1000]] }
  - { name: M4_tower_right, box: [[320, 0, 520], [340, 300, 1000]] }
  - { name: S1_tower_top, box: [[20, 0, 980], [320, 300, 1000]] }
  - { name: S2_tower_shelf, box: [[20, 0, 740], [320, 300, 760]] }
