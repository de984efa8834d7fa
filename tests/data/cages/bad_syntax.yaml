cages:
  - { name: a, box: [[0, 0, 0], [10, 10, 10]]
