# Cage version of the paper design 'office_box_2' (tests/decomposition fixtures): one box per board.
# Boards as in configs/designs/specs/office_box_2.yaml; features (reliefs, rounded corners) dropped.
units: mm
cages:
  - { name: A1_side_left, box: [[0, 0, 0], [18, 300, 400]] }
  - { name: A2_side_right, box: [[282, 0, 0], [300, 300, 400]] }
  - { name: S1_bottom, box: [[18, 0, 0], [282, 300, 18]] }
  - { name: S2_top, box: [[18, 0, 382], [282, 300, 400]] }
  - { name: D_shelf, box: [[18, 0, 191], [282, 300, 209]] }
  - { name: H1_divider_lower, box: [[141, 0, 18], [159, 300, 191]] }
  - { name: H2_divider_upper, box: [[141, 0, 209], [159, 300, 382]] }
  - { name: X1_cell_shelf_lower_left, box: [[18, 0, 96], [141, 300, 114]] }
  - { name: X2_cell_shelf_upper_right, box: [[159, 0, 287], [282, 300, 305]] }
  - { name: K_back, box: [[0, 300, 0], [300, 318, 400]] }
