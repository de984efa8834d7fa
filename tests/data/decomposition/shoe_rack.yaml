# Cage version of the paper design 'shoe_rack' (tests/decomposition fixtures): one box per board.
# Boards as in configs/designs/specs/shoe_rack.yaml; features (reliefs, rounded corners) dropped.
units: mm
cages:
  - { name: W1_side_left, box: [[0, 0, 0], [18, 350, 600]] }
  - { name: W2_side_right, box: [[482, 0, 0], [500, 350, 600]] }
  - { name: top, box: [[0, 0, 600], [500, 350, 618]] }
  - { name: bottom_shelf, box: [[18, 0, 0], [482, 350, 18]] }
  - { name: shelf_1, box: [[18, 0, 150], [482, 250, 168]] }
  - { name: shelf_2, box: [[18, 0, 300], [482, 250, 318]] }
  - { name: shelf_3, box: [[18, 0, 450], [482, 250, 468]] }
  - { name: back_panel, box: [[18, 332, 18], [482, 350, 268]] }
  - { name: heel_stop, box: [[18, 232, 168], [482, 250, 208]] }
