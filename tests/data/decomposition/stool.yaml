# Cage version of the paper design 'stool' (tests/decomposition fixtures): one box per board.
# Boards as in configs/designs/specs/stool.yaml; features (reliefs, rounded corners) dropped.
units: mm
cages:
  - { name: leg_front_left, box: [[0, 0, 0], [40, 40, 800]] }
  - { name: leg_front_right, box: [[400, 0, 0], [440, 40, 800]] }
  - { name: leg_back_left, box: [[0, 400, 0], [40, 440, 800]] }
  - { name: leg_back_right, box: [[400, 400, 0], [440, 440, 800]] }
  - { name: seat, box: [[0, 0, 800], [440, 440, 820]] }
  - { name: seat_batten, box: [[0, 200, 760], [440, 240, 800]] }
  - { name: foot_rest, box: [[40, 0, 300], [400, 40, 330]] }
  - { name: stretcher_back, box: [[40, 400, 300], [400, 440, 330]] }
  - { name: stretcher_left, box: [[0, 40, 450], [40, 400, 480]] }
  - { name: stretcher_right, box: [[400, 40, 450], [440, 400, 480]] }
  - { name: stretcher_low, box: [[40, 0, 120], [400, 40, 150]] }
