# Hand truck (paper Fig. 1; Table 1: 10 parts). Co-decomposes with ladder.yaml and stool.yaml.
# Upright hand truck: a 440 x 440 nose plate on the floor, two uprights of two 800 sticks each
# standing on its rear edge, four rung cross bars, an axle bar behind the uprights (the paper's
# wheel set would mount on it). 1620 high.
name: hand_truck
units: mm
description: hand truck 440 wide, 1620 high, nose plate 440 x 440
boards:
  - { name: nose_plate, box: [[0, 0, 0], [440, 440, 20]] }                   # = stool seat
  - { name: upright_left_lower,  box: [[0, 400, 20], [40, 440, 820]] }        # = ladder rail_left_lower
  - { name: upright_left_upper,  box: [[0, 400, 820], [40, 440, 1620]] }      # = ladder rail_left_upper
  - { name: upright_right_lower, box: [[400, 400, 20], [440, 440, 820]] }     # = ladder rail_right_lower
  - { name: upright_right_upper, box: [[400, 400, 820], [440, 440, 1620]] }   # = ladder rail_right_upper
  - { name: cross_bar_1, box: [[40, 400, 300], [400, 440, 330]] }    # = ladder rung_1
  - { name: cross_bar_2, box: [[40, 400, 700], [400, 440, 730]] }    # = ladder rung_2
  - { name: cross_bar_3, box: [[40, 400, 1100], [400, 440, 1130]] }  # = ladder rung_3
  - { name: handle_bar,  box: [[40, 400, 1500], [400, 440, 1530]] }  # = ladder rung_4
  - { name: axle_bar, box: [[0, 440, 60], [440, 480, 100]] }          # = stool seat_batten
