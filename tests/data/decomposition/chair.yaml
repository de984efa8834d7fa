# Cage version of the paper design 'chair' (tests/decomposition fixtures): one box per board.
# Boards as in configs/designs/specs/chair.yaml; features (reliefs, rounded corners) dropped.
units: mm
cages:
  - { name: front_side_left, box: [[0, 0, 0], [20, 220, 400]] }
  - { name: front_side_right, box: [[380, 0, 0], [400, 220, 400]] }
  - { name: rear_upright_left, box: [[0, 220, 0], [20, 420, 840]] }
  - { name: rear_upright_right, box: [[380, 220, 0], [400, 420, 840]] }
  - { name: seat_front, box: [[0, 0, 400], [400, 220, 420]] }
  - { name: seat_rear, box: [[20, 220, 400], [380, 420, 420]] }
  - { name: back, box: [[20, 400, 420], [380, 420, 840]] }
  - { name: apron_front, box: [[20, 0, 300], [380, 20, 400]] }
