# Cage version of the paper design 'hand_truck' (tests/decomposition fixtures): one box per board.
# Boards as in configs/designs/specs/hand_truck.yaml; features (reliefs, rounded corners) dropped.
units: mm
cages:
  - { name: nose_plate, box: [[0, 0, 0], [440, 440, 20]] }
  - { name: upright_left_lower, box: [[0, 400, 20], [40, 440, 820]] }
  - { name: upright_left_upper, box: [[0, 400, 820], [40, 440, 1620]] }
  - { name: upright_right_lower, box: [[400, 400, 20], [440, 440, 820]] }
  - { name: upright_right_upper, box: [[400, 400, 820], [440, 440, 1620]] }
  - { name: cross_bar_1, box: [[40, 400, 300], [400, 440, 330]] }
  - { name: cross_bar_2, box: [[40, 400, 700], [400, 440, 730]] }
  - { name: cross_bar_3, box: [[40, 400, 1100], [400, 440, 1130]] }
  - { name: handle_bar, box: [[40, 400, 1500], [400, 440, 1530]] }
  - { name: axle_bar, box: [[0, 440, 60], [440, 480, 100]] }
