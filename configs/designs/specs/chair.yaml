# Chair (paper Figs. 3, 4, 6; Table 1: 8 parts). Co-decomposes with step_ladder.yaml.
# Board chair, 400 wide, 420 deep, seat at 420, back to 840: front leg panels, tall rear side
# uprights, a two-board seat and a back with a 3 mm relief (a local feature, paper section 7).
name: chair
units: mm
description: board chair, seat 420 high, back 840 high, relief on the back
boards:
  - { name: front_side_left,  box: [[0, 0, 0], [20, 220, 400]] }     # = ladder front_side_left
  - { name: front_side_right, box: [[380, 0, 0], [400, 220, 400]] }  # = ladder front_side_right
  - { name: rear_upright_left,  box: [[0, 220, 0], [20, 420, 840]] }   # = ladder rear_upright_left
  - { name: rear_upright_right, box: [[380, 220, 0], [400, 420, 840]] }  # = ladder rear_upright_right
  - { name: seat_front, box: [[0, 0, 400], [400, 220, 420]] }    # = ladder tread_1
  - { name: seat_rear, box: [[20, 220, 400], [380, 420, 420]] }  # ~ ladder tread_2 (resized 90%)
  - { name: back, box: [[20, 400, 420], [380, 420, 840]] }       # = ladder back_panel
  - { name: apron_front, box: [[20, 0, 300], [380, 20, 400]] }   # = ladder apron_front
features:
  - { name: back_relief, type: relief, box: [[80, 397, 560], [320, 400, 760]] }
