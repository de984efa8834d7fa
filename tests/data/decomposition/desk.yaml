# Cage version of the paper design 'desk' (tests/decomposition fixtures): one box per board.
# Boards as in configs/designs/specs/desk.yaml; features (reliefs, rounded corners) dropped.
units: mm
cages:
  - { name: side_left, box: [[0, 0, 0], [25, 650, 700]] }
  - { name: side_right, box: [[875, 0, 0], [900, 650, 700]] }
  - { name: top, box: [[0, 0, 700], [900, 650, 725]] }
  - { name: modesty_panel, box: [[25, 625, 375], [875, 650, 700]] }
  - { name: hutch_back, box: [[0, 625, 725], [900, 650, 1175]] }
  - { name: foot_rest, box: [[25, 300, 0], [875, 325, 100]] }
