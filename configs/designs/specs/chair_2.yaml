# Chair 2 of 2 (paper Fig. 13b; Table 1: 5 parts). Co-decomposes with bookshelf.yaml, table.yaml
# and chair_1.yaml. The same chair as chair_1 but with its apron at the back, under the back
# board (it uses its own five parts: the table and both chairs stand at once).
name: chair_2
units: mm
description: board chair, seat 420, back 820, rear apron
boards:
  - { name: side_left,  box: [[0, 0, 0], [20, 400, 420]] }      # = bookshelf bench_end_right
  - { name: side_right, box: [[440, 0, 0], [460, 400, 420]] }   # = bookshelf top_shelf
  - { name: seat, box: [[20, 0, 400], [440, 400, 420]] }        # = bookshelf bench_top_right
  - { name: back, box: [[20, 380, 420], [440, 400, 820]] }      # = bookshelf bench_bottom_right
  - { name: apron, box: [[20, 380, 300], [440, 400, 400]] }     # = bookshelf back_rail_right
