# Cage version of the paper design 'office_box_1' (tests/decomposition fixtures): one box per board.
# Boards as in configs/designs/specs/office_box_1.yaml; features (reliefs, rounded corners) dropped.
units: mm
cages:
  - { name: A1_bottom, box: [[0, 0, 0], [400, 300, 18]] }
  - { name: A2_top, box: [[0, 0, 282], [400, 300, 300]] }
  - { name: S1_end_left, box: [[0, 0, 18], [18, 300, 282]] }
  - { name: S2_end_right, box: [[382, 0, 18], [400, 300, 282]] }
  - { name: D_divider, box: [[191, 0, 18], [209, 300, 282]] }
  - { name: H1_shelf_left, box: [[18, 0, 141], [191, 300, 159]] }
  - { name: H2_shelf_right, box: [[209, 0, 141], [382, 300, 159]] }
  - { name: X1_cell_divider, box: [[96, 0, 159], [114, 300, 282]] }
  - { name: K_back, box: [[0, 300, 0], [400, 318, 300]] }
