# Table (paper Fig. 13b; Table 1: 6 parts). Co-decomposes with bookshelf.yaml, chair_1.yaml and
# chair_2.yaml (16 common parts: the table's 6 and each chair's 5; the bookshelf uses all but the
# table top). Small dining table 900 x 600, 720 high, 40 x 40 legs set in 50 from the edges, a
# batten under the top. The top's vertical edges are rounded (r = 20), a local feature that
# stays on the table (the bookshelf does not use the top).
name: table
units: mm
description: dining table 900 x 600 x 720, rounded top corners
boards:
  - { name: top, box: [[0, 0, 695], [900, 600, 720]], round: { radius: 20, axis: z, segments: 6 } }
  - { name: leg_front_left,  box: [[50, 50, 0], [90, 90, 695]] }      # = bookshelf post_front_left
  - { name: leg_front_right, box: [[810, 50, 0], [850, 90, 695]] }    # = bookshelf post_front_right
  - { name: leg_back_left,   box: [[50, 510, 0], [90, 550, 695]] }    # = bookshelf post_back_left
  - { name: leg_back_right,  box: [[810, 510, 0], [850, 550, 695]] }  # = bookshelf post_back_right
  - { name: batten, box: [[50, 90, 655], [90, 510, 695]] }            # = bookshelf gallery_rail, between the left legs
