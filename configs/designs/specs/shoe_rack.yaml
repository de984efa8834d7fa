# Shoe rack (paper Figs. 19, 20; Table 1: 9 parts). Co-decomposes with laundry_box.yaml (10 common
# parts: 8 shared, one heel stop only here, one lid handle only there). 500 x 350 x 618, 18 mm
# boards: W sides, lid as the top, the laundry box bottom as the bottom shelf, its four 464 x 250
# wall slats as three shelves and a lower back panel.
name: shoe_rack
units: mm
description: shoe rack 500 x 350 x 618, four levels
boards:
  - { name: W1_side_left,  box: [[0, 0, 0], [18, 350, 600]] }       # = laundry W1_side_left
  - { name: W2_side_right, box: [[482, 0, 0], [500, 350, 600]] }    # = laundry W2_side_right
  - { name: top, box: [[0, 0, 600], [500, 350, 618]] }              # = laundry lid
  - { name: bottom_shelf, box: [[18, 0, 0], [482, 350, 18]] }       # = laundry bottom
  - { name: shelf_1, box: [[18, 0, 150], [482, 250, 168]] }         # = laundry front_slat_lower
  - { name: shelf_2, box: [[18, 0, 300], [482, 250, 318]] }         # = laundry front_slat_upper
  - { name: shelf_3, box: [[18, 0, 450], [482, 250, 468]] }         # = laundry back_slat_upper
  - { name: back_panel, box: [[18, 332, 18], [482, 350, 268]] }     # = laundry back_slat_lower
  - { name: heel_stop, box: [[18, 232, 168], [482, 250, 208]] }     # shoe rack only
