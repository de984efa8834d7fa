# Step ladder (paper Figs. 3, 4, 6, 8; Table 1: 9 parts). Co-decomposes with chair.yaml.
# Two-step library ladder, 400 wide, 420 deep, top tread at 860: a low front frame (the first
# step), tall rear uprights, a back panel under the top tread. 20 mm boards.
name: step_ladder
units: mm
description: two-step step ladder, 400 x 420 x 860
boards:
  - { name: front_side_left,  box: [[0, 0, 0], [20, 220, 400]] }
  - { name: front_side_right, box: [[380, 0, 0], [400, 220, 400]] }
  - { name: rear_upright_left,  box: [[0, 220, 0], [20, 420, 840]] }
  - { name: rear_upright_right, box: [[380, 220, 0], [400, 420, 840]] }
  - { name: tread_1, box: [[0, 0, 400], [400, 220, 420]] }      # = chair seat_front
  - { name: apron_front, box: [[20, 0, 300], [380, 20, 400]] }  # = chair apron_front
  - { name: back_panel, box: [[20, 400, 420], [380, 420, 840]] }  # = chair back
  - { name: riser_top, box: [[20, 220, 740], [380, 240, 840]] }   # ladder only
  - { name: tread_2, box: [[0, 220, 840], [400, 420, 860]] }    # ~ chair seat_rear (90% volume)
