# STEP LADDER of the paper's STEP LADDER-CHAIR example (Fig. 3, 6, 8): two steps on stepped side
# boards (a low front pair and a tall back pair), a riser between the steps and a stretcher
# under each step. Nine 20 mm boards, about the chair's volume so that co-decomposition can
# match them. x is the width, y the depth (the climber stands at y = 0), z up.
units: mm
cages:
  - { name: side_front_left,  box: [[0, 0, 0], [20, 300, 250]] }
  - { name: side_front_right, box: [[380, 0, 0], [400, 300, 250]] }
  - { name: side_back_left,   box: [[0, 300, 0], [20, 600, 500]] }
  - { name: side_back_right,  box: [[380, 300, 0], [400, 600, 500]] }
  - { name: step_low,         box: [[0, 0, 250], [400, 300, 270]] }
  - { name: step_high,        box: [[0, 300, 500], [400, 600, 520]] }
  - { name: riser,            box: [[20, 300, 250], [380, 320, 500]] }
  - { name: stretcher_front,  box: [[20, 0, 150], [380, 20, 250]] }
  - { name: stretcher_back,   min: [20, 580, 400], size: [360, 20, 100] }
