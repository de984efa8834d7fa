# Three cages in cm for hand-checked contacts: a base board, a post standing on its left end,
# and an arm leaning on the post's right face. base-post touch at z = 1 cm (normal +z from base),
# post-arm at x = 1 cm (normal +x from post); base and arm do not touch.
units: cm
cages:
  - { name: base, box: [[0, 0, 0], [10, 4, 1]] }
  - { name: post, min: [0, 0, 1], size: [1, 4, 5] }
  - name: arm
    box: [[1, 0, 5], [6, 4, 6]]
