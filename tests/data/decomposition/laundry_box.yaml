# Cage version of the paper design 'laundry_box' (tests/decomposition fixtures): one box per board.
# Boards as in configs/designs/specs/laundry_box.yaml; features (reliefs, rounded corners) dropped.
units: mm
cages:
  - { name: W1_side_left, box: [[0, 0, 0], [18, 350, 600]] }
  - { name: W2_side_right, box: [[482, 0, 0], [500, 350, 600]] }
  - { name: bottom, box: [[18, 0, 0], [482, 350, 18]] }
  - { name: front_slat_lower, box: [[18, 0, 18], [482, 18, 268]] }
  - { name: front_slat_upper, box: [[18, 0, 318], [482, 18, 568]] }
  - { name: back_slat_lower, box: [[18, 332, 18], [482, 350, 268]] }
  - { name: back_slat_upper, box: [[18, 332, 318], [482, 350, 568]] }
  - { name: lid, box: [[0, 0, 600], [500, 350, 618]] }
  - { name: lid_handle, box: [[190, 160, 618], [310, 190, 648]] }
