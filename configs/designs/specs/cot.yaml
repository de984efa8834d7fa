# Cot (paper Fig. 13a; Table 1: 5 parts). Co-decomposes with bed.yaml and desk.yaml.
# Narrow day cot, 1850 x 650, platform top at 325, two 700 high end panels and a guard rail on
# one side. 25 mm boards; every board is also a board of the bed or of the desk.
name: cot
units: mm
description: day cot 1850 x 650, ends 700 high, side guard
boards:
  - { name: end_left,  box: [[0, 0, 0], [25, 650, 700]] }          # = desk side_left
  - { name: end_right, box: [[1825, 0, 0], [1850, 650, 700]] }     # = desk side_right
  - { name: platform_a, box: [[25, 0, 300], [925, 650, 325]] }     # = bed platform_head
  - { name: platform_b, box: [[925, 0, 300], [1825, 650, 325]] }   # = bed platform_middle
  - { name: guard, box: [[500, 0, 325], [1350, 25, 650]] }          # = bed center_support
