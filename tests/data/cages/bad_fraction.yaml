units: mm
cages:
  - { name: a, box: [[0, 0, 0], [10.0005, 10, 10]] }
