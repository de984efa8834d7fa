# Ladder (paper Fig. 1; Table 1: 9 parts). Co-decomposes with stool.yaml and hand_truck.yaml
# (11 common parts, all of them used by the stool). 1600 high, 440 wide; each rail is two
# 40 x 40 x 800 sticks (the stool's legs), five 360 x 40 x 30 rungs (the stool's stretchers).
name: ladder
units: mm
description: ladder 440 wide, 1600 high, five rungs
boards:
  - { name: rail_left_lower,  box: [[0, 0, 0], [40, 40, 800]] }       # = stool leg_front_left
  - { name: rail_left_upper,  box: [[0, 0, 800], [40, 40, 1600]] }    # = stool leg_back_left
  - { name: rail_right_lower, box: [[400, 0, 0], [440, 40, 800]] }    # = stool leg_front_right
  - { name: rail_right_upper, box: [[400, 0, 800], [440, 40, 1600]] } # = stool leg_back_right
  - { name: rung_1, box: [[40, 0, 250], [400, 40, 280]] }    # = stool foot_rest
  - { name: rung_2, box: [[40, 0, 530], [400, 40, 560]] }    # = stool stretcher_back
  - { name: rung_3, box: [[40, 0, 810], [400, 40, 840]] }    # = stool stretcher_left
  - { name: rung_4, box: [[40, 0, 1090], [400, 40, 1120]] }  # = stool stretcher_right
  - { name: rung_5, box: [[40, 0, 1370], [400, 40, 1400]] }  # = stool stretcher_low
