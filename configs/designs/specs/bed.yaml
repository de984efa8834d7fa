# Bed (paper Fig. 13a; Table 1: 8 parts). Co-decomposes with cot.yaml and desk.yaml (11 common
# parts). Single platform bed, 2000 x 900 (x long, y wide), platform top at 350, headboard 900,
# footboard 450, 25 mm boards. The platform is three 650 x 900 panels (the paper splits the
# large planar cage of BED by hand; here the designer made it of panels sized like the desk top).
name: bed
units: mm
description: single bed 2000 x 900, headboard 900, platform at 350
boards:
  - { name: headboard, box: [[0, 0, 0], [25, 900, 900]] }
  - { name: footboard, box: [[1975, 0, 0], [2000, 900, 450]] }   # = desk hutch_back
  - { name: rail_left,  box: [[25, 0, 175], [1975, 25, 325]] }
  - { name: rail_right, box: [[25, 875, 175], [1975, 900, 325]] }
  - { name: platform_head,   box: [[25, 0, 325], [675, 900, 350]] }     # = desk top, cot platform_a
  - { name: platform_middle, box: [[675, 0, 325], [1325, 900, 350]] }   # = cot platform_b
  - { name: platform_foot,   box: [[1325, 0, 325], [1975, 900, 350]] }
  - { name: center_support,  box: [[988, 25, 0], [1013, 875, 325]] }     # = desk modesty_panel, cot guard
