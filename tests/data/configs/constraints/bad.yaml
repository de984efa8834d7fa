# One problem per rule (and a few in the constraints map itself), each at a known line:col.
name: constraints_bad
units: cm
designs:
  - { name: step_ladder, mesh: ../designs/chair.obj }
  - { name: chair, cages: ../designs/shelf.yaml }
pipeline:
  - { type: exporters.cages }
constraints:
  keys_stay_puts: true
  keys_stay_put: "yes"
  functional_stability:
    - { design: step_lader, region: [[0, 0, 30], [60, 50, 32]], forbid: [-z] }
    - { design: chair, region: [[0, 0, 30], [60, 50]], forbid: [-z] }
    - { design: chair, region: [[0, 0, 32], [60, 50, 30]], forbid: [-z] }
    - { design: chair, region: [[0, 0.00001, 30], [60, abc, 32]], forbid: [-z] }
    - { design: chair, region: [[0, 0, 30], [60, 50, 32]], forbid: [-z, up, -z] }
    - { design: chair, region: [[0, 0, 30], [60, 50, 32]], forbid: -z }
    - { design: chair, region: [[0, 0, 30], [60, 50, 32]], forbid: [+x], color: red }
    - { design: chair, forbid: [+x] }
    - { design: chair, region: [[0, 0, 30], [60, 50, 32]], forbid: [+y] }
    - { design: chair, region: [[0, 0, 30.0], [60, 50, 32]], forbid: [+x] }
    - 42
