# Cage version of the paper design 'step_ladder' (tests/decomposition fixtures): one box per board.
# Boards as in configs/designs/specs/step_ladder.yaml; features (reliefs, rounded corners) dropped.
units: mm
cages:
  - { name: front_side_left, box: [[0, 0, 0], [20, 220, 400]] }
  - { name: front_side_right, box: [[380, 0, 0], [400, 220, 400]] }
  - { name: rear_upright_left, box: [[0, 220, 0], [20, 420, 840]] }
  - { name: rear_upright_right, box: [[380, 220, 0], [400, 420, 840]] }
  - { name: tread_1, box: [[0, 0, 400], [400, 220, 420]] }
  - { name: apron_front, box: [[20, 0, 300], [380, 20, 400]] }
  - { name: back_panel, box: [[20, 400, 420], [380, 420, 840]] }
  - { name: riser_top, box: [[20, 220, 740], [380, 240, 840]] }
  - { name: tread_2, box: [[0, 220, 840], [400, 420, 860]] }
