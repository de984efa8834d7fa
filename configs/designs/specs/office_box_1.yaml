# Office box 1 of 3 (paper Figs. 16, 18; Table 1: 9 parts). The three office boxes share 11
# common parts (300 deep, 18 thick): A1, A2 400 long; S1, S2, D 264; H1, H2 173; X1, X2 123;
# the back K 400 x 300; and the riser shelf R 400 x 200 (box 3 only).
# Wide pigeonhole box 400 x 318 x 300: A bottom and top, S ends, D centre divider, H shelves,
# X1 a small divider in the upper left cell, K back.
name: office_box_1
units: mm
description: desktop pigeonhole box, four cells, 400 x 318 x 300
boards:
  - { name: A1_bottom, box: [[0, 0, 0], [400, 300, 18]] }
  - { name: A2_top,    box: [[0, 0, 282], [400, 300, 300]] }
  - { name: S1_end_left,  box: [[0, 0, 18], [18, 300, 282]] }
  - { name: S2_end_right, box: [[382, 0, 18], [400, 300, 282]] }
  - { name: D_divider,    box: [[191, 0, 18], [209, 300, 282]] }
  - { name: H1_shelf_left,  box: [[18, 0, 141], [191, 300, 159]] }
  - { name: H2_shelf_right, box: [[209, 0, 141], [382, 300, 159]] }
  - { name: X1_cell_divider, box: [[96, 0, 159], [114, 300, 282]] }
  - { name: K_back, box: [[0, 300, 0], [400, 318, 300]] }
