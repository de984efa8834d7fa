# Cage version of the paper design 'bookshelf' (tests/decomposition fixtures): one box per board.
# Boards as in configs/designs/specs/bookshelf.yaml; features (reliefs, rounded corners) dropped.
units: mm
cages:
  - { name: bench_end_left, box: [[0, 0, 0], [20, 400, 420]] }
  - { name: bench_middle, box: [[440, 0, 0], [460, 400, 420]] }
  - { name: bench_end_right, box: [[880, 0, 0], [900, 400, 420]] }
  - { name: bench_bottom_left, box: [[20, 0, 0], [440, 400, 20]] }
  - { name: bench_bottom_right, box: [[460, 0, 0], [880, 400, 20]] }
  - { name: bench_top_left, box: [[20, 0, 400], [440, 400, 420]] }
  - { name: bench_top_right, box: [[460, 0, 400], [880, 400, 420]] }
  - { name: back_rail_left, box: [[20, 380, 300], [440, 400, 400]] }
  - { name: back_rail_right, box: [[460, 380, 300], [880, 400, 400]] }
  - { name: post_front_left, box: [[0, 0, 420], [40, 40, 1115]] }
  - { name: post_front_right, box: [[460, 0, 420], [500, 40, 1115]] }
  - { name: post_back_left, box: [[0, 360, 420], [40, 400, 1115]] }
  - { name: post_back_right, box: [[460, 360, 420], [500, 400, 1115]] }
  - { name: top_shelf, box: [[40, 0, 1095], [460, 400, 1115]] }
  - { name: gallery_rail, box: [[40, 0, 420], [460, 40, 460]] }
