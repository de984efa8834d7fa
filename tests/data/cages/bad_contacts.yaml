# As exporters.cages writes it, then edited by hand: the arm was moved up by 10 mm and a foot
# was added under the base, without updating the contacts; two entries were wrong to begin with.
format: rif-cages/1
design: tiny
units: mm
cages:
  - { name: base, box: [[0, 0, 0], [100, 40, 10]] }
  - { name: post, box: [[0, 0, 10], [10, 40, 70]] }
  - { name: arm, box: [[10, 0, 60], [60, 40, 70]] }
  - { name: foot, box: [[0, 0, -10], [100, 40, 0]] }
contacts:
  - { a: base, b: post, normal: -z, rectangle: [[0, 0, 10], [10, 40, 10]] }
  - { a: post, b: arm, normal: +x, rectangle: [[10, 0, 50], [10, 40, 60]] }
  - { a: base, b: arm, normal: +z, rectangle: [[10, 0, 10], [60, 40, 10]] }
