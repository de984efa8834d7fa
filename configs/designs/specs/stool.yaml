# Stool (paper Fig. 1; Table 1: 11 parts). Co-decomposes with ladder.yaml and hand_truck.yaml.
# Bar stool, seat at 820 on four 40 x 40 x 800 legs, five rung stretchers (the front one at 300
# is the foot rest),
# a batten under the seat. Uses every common part of the three designs.
name: stool
units: mm
description: bar stool 440 x 440, seat at 820
boards:
  - { name: leg_front_left,  box: [[0, 0, 0], [40, 40, 800]] }
  - { name: leg_front_right, box: [[400, 0, 0], [440, 40, 800]] }
  - { name: leg_back_left,   box: [[0, 400, 0], [40, 440, 800]] }
  - { name: leg_back_right,  box: [[400, 400, 0], [440, 440, 800]] }
  - { name: seat, box: [[0, 0, 800], [440, 440, 820]] }              # = hand truck nose_plate
  - { name: seat_batten, box: [[0, 200, 760], [440, 240, 800]] }     # = hand truck axle_bar
  - { name: foot_rest, box: [[40, 0, 300], [400, 40, 330]] }
  - { name: stretcher_back,  box: [[40, 400, 300], [400, 440, 330]] }
  - { name: stretcher_left,  box: [[0, 40, 450], [40, 400, 480]] }
  - { name: stretcher_right, box: [[400, 40, 450], [440, 400, 480]] }
  - { name: stretcher_low, box: [[40, 0, 120], [400, 40, 150]] }
