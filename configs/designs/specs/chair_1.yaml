# Chair 1 of 2 (paper Fig. 13b; Table 1: 5 parts). Co-decomposes with bookshelf.yaml, table.yaml
# and chair_2.yaml. Board chair 460 wide, 400 deep, seat at 420, back to 820: two side panels
# as legs, seat between them, back standing on the seat, front apron. Its four big boards are
# all 420 x 400 x 20, like the bookshelf's.
name: chair_1
units: mm
description: board chair, seat 420, back 820, front apron
boards:
  - { name: side_left,  box: [[0, 0, 0], [20, 400, 420]] }      # = bookshelf bench_end_left
  - { name: side_right, box: [[440, 0, 0], [460, 400, 420]] }   # = bookshelf bench_middle
  - { name: seat, box: [[20, 0, 400], [440, 400, 420]] }        # = bookshelf bench_top_left
  - { name: back, box: [[20, 380, 420], [440, 400, 820]] }      # = bookshelf bench_bottom_left
  - { name: apron, box: [[20, 0, 300], [440, 20, 400]] }        # = bookshelf back_rail_left
