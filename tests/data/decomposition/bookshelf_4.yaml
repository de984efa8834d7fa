# Cage version of the paper design 'bookshelf_4' (tests/decomposition fixtures): one box per board.
# Boards as in configs/designs/specs/bookshelf_4.yaml; features (reliefs, rounded corners) dropped.
units: mm
cages:
  - { name: L1_tower_left, box: [[0, 0, 0], [20, 300, 980]] }
  - { name: L2_tower_right, box: [[320, 0, 0], [340, 300, 980]] }
  - { name: S1_tower_top, box: [[20, 0, 960], [320, 300, 980]] }
  - { name: S2_tower_middle, box: [[20, 0, 480], [320, 300, 500]] }
  - { name: M1_annex_bottom, box: [[340, 0, 0], [820, 300, 20]] }
  - { name: M4_annex_middle, box: [[340, 0, 240], [820, 300, 260]] }
  - { name: M2_annex_top, box: [[340, 0, 460], [820, 300, 480]] }
  - { name: M3_annex_end, box: [[820, 0, 0], [840, 300, 480]] }
