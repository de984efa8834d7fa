units: mm
cages:
  - { name: a, box: [[0, 0, 0], [10, 10, 10]] }
  - { name: b, min: [10, 0, 0], sise: [10, 10, 10] }
