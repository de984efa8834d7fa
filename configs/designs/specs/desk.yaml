# Desk (paper Fig. 13a; Table 1: 6 parts). Co-decomposes with bed.yaml and cot.yaml.
# Compact desk, 900 x 650, top at 725, side panels as legs, a modesty panel, a 450 high back
# upstand on the top and a foot rest. 25 mm boards.
name: desk
units: mm
description: compact desk 900 x 650, top at 725, back upstand
boards:
  - { name: side_left,  box: [[0, 0, 0], [25, 650, 700]] }       # = cot end_left
  - { name: side_right, box: [[875, 0, 0], [900, 650, 700]] }    # = cot end_right
  - { name: top, box: [[0, 0, 700], [900, 650, 725]] }           # = bed platform_head
  - { name: modesty_panel, box: [[25, 625, 375], [875, 650, 700]] }  # = bed center_support
  - { name: hutch_back, box: [[0, 625, 725], [900, 650, 1175]] }     # = bed footboard
  - { name: foot_rest, box: [[25, 300, 0], [875, 325, 100]] }        # desk only
