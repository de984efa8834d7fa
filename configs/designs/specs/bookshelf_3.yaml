# Bookshelf 3 of 4 (paper Figs. 11, 17): the same eight boards as bookshelf_1.
# A wide low cabinet (L bottom and middle, M ends) carrying a narrow tower on its left (M sides,
# S top and S shelf). 980 x 300 x 1000.
name: bookshelf_3
units: mm
description: low cabinet with a tower on the left, 980 x 300 x 1000
boards:
  - { name: L1_bottom, box: [[0, 0, 0], [980, 300, 20]] }
  - { name: M1_end_left,  box: [[0, 0, 20], [20, 300, 500]] }
  - { name: M2_end_right, box: [[960, 0, 20], [980, 300, 500]] }
  - { name: L2_middle, box: [[0, 0, 500], [980, 300, 520]] }
  - { name: M3_tower_left,  box: [[0, 0, 520], [20, 300, 1000]] }
  - { name: M4_tower_right, box: [[320, 0, 520], [340, 300, 1000]] }
  - { name: S1_tower_top,   box: [[20, 0, 980], [320, 300, 1000]] }
  - { name: S2_tower_shelf, box: [[20, 0, 740], [320, 300, 760]] }
