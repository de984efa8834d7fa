# Cage version of the paper design 'ladder' (tests/decomposition fixtures): one box per board.
# Boards as in configs/designs/specs/ladder.yaml; features (reliefs, rounded corners) dropped.
units: mm
cages:
  - { name: rail_left_lower, box: [[0, 0, 0], [40, 40, 800]] }
  - { name: rail_left_upper, box: [[0, 0, 800], [40, 40, 1600]] }
  - { name: rail_right_lower, box: [[400, 0, 0], [440, 40, 800]] }
  - { name: rail_right_upper, box: [[400, 0, 800], [440, 40, 1600]] }
  - { name: rung_1, box: [[40, 0, 250], [400, 40, 280]] }
  - { name: rung_2, box: [[40, 0, 530], [400, 40, 560]] }
  - { name: rung_3, box: [[40, 0, 810], [400, 40, 840]] }
  - { name: rung_4, box: [[40, 0, 1090], [400, 40, 1120]] }
  - { name: rung_5, box: [[40, 0, 1370], [400, 40, 1400]] }
