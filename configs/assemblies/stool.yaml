# A small stool as a joint-level assembly: four legs, four aprons between them, and a seat that
# lifts off as the key (+z). The south and north aprons slide out of their legs horizontally
# (-y, +y), the west and east ones along x (+x, -x): with the seat on, every leg is held in two
# different directions, so no part or group can move; the seat is the only key.
name: stool
units: mm
parts:
  - { name: seat,    box: [[0, 0, 400], [400, 400, 420]] }
  - { name: leg_sw,  box: [[0, 0, 0], [40, 40, 400]] }
  - { name: leg_se,  box: [[360, 0, 0], [400, 40, 400]] }
  - { name: leg_nw,  box: [[0, 360, 0], [40, 400, 400]] }
  - { name: leg_ne,  box: [[360, 360, 0], [400, 400, 400]] }
  - { name: apron_s, box: [[40, 0, 300], [360, 40, 400]] }
  - { name: apron_n, box: [[40, 360, 300], [360, 400, 400]] }
  - { name: apron_w, box: [[0, 40, 300], [40, 360, 400]] }
  - { name: apron_e, box: [[360, 40, 300], [400, 360, 400]] }
joints:
  - { a: seat, b: leg_sw, free: +z }
  - { a: seat, b: leg_se, free: +z }
  - { a: seat, b: leg_nw, free: +z }
  - { a: seat, b: leg_ne, free: +z }
  - { a: seat, b: apron_s, free: +z }
  - { a: seat, b: apron_n, free: +z }
  - { a: seat, b: apron_w, free: +z }
  - { a: seat, b: apron_e, free: +z }
  - { a: apron_s, b: leg_sw, free: -y }
  - { a: apron_s, b: leg_se, free: -y }
  - { a: apron_n, b: leg_nw, free: +y }
  - { a: apron_n, b: leg_ne, free: +y }
  - { a: apron_w, b: leg_sw, free: +x }
  - { a: apron_w, b: leg_nw, free: +x }
  - { a: apron_e, b: leg_se, free: -x }
  - { a: apron_e, b: leg_ne, free: -x }
keys: [seat]
