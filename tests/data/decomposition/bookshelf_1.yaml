# Cage version of the paper design 'bookshelf_1' (tests/decomposition fixtures): one box per board.
# Boards as in configs/designs/specs/bookshelf_1.yaml; features (reliefs, rounded corners) dropped.
units: mm
cages:
  - { name: L1_side_left, box: [[0, 0, 0], [20, 300, 980]] }
  - { name: L2_side_right, box: [[500, 0, 0], [520, 300, 980]] }
  - { name: M1_shelf_bottom, box: [[20, 0, 0], [500, 300, 20]] }
  - { name: M2_shelf_low, box: [[20, 0, 320], [500, 300, 340]] }
  - { name: M3_shelf_high, box: [[20, 0, 640], [500, 300, 660]] }
  - { name: M4_shelf_top, box: [[20, 0, 960], [500, 300, 980]] }
  - { name: S1_divider_low, box: [[250, 0, 20], [270, 300, 320]] }
  - { name: S2_divider_mid, box: [[250, 0, 340], [270, 300, 640]] }
