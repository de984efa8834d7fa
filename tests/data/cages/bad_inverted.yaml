cages:
  - { name: a, box: [[0, 0, 0], [10, 0, 10]] }
  - { name: b, min: [0, 0, 10], size: [10, 10, -1] }
