# Laundry box (paper Figs. 19, 20; Table 1: 9 parts). Co-decomposes with shoe_rack.yaml.
# Laundry box 500 x 350 x 648 with a lid: W sides, a bottom, two slats on the front and two on
# the back (gaps for air), the lid on the sides and a handle on the lid. 18 mm boards.
name: laundry_box
units: mm
description: slatted laundry box 500 x 350, lid with handle
boards:
  - { name: W1_side_left,  box: [[0, 0, 0], [18, 350, 600]] }
  - { name: W2_side_right, box: [[482, 0, 0], [500, 350, 600]] }
  - { name: bottom, box: [[18, 0, 0], [482, 350, 18]] }
  - { name: front_slat_lower, box: [[18, 0, 18], [482, 18, 268]] }
  - { name: front_slat_upper, box: [[18, 0, 318], [482, 18, 568]] }
  - { name: back_slat_lower,  box: [[18, 332, 18], [482, 350, 268]] }
  - { name: back_slat_upper,  box: [[18, 332, 318], [482, 350, 568]] }
  - { name: lid, box: [[0, 0, 600], [500, 350, 618]] }
  - { name: lid_handle, box: [[190, 160, 618], [310, 190, 648]] }     # laundry box only
