# Functional-stability constraints that are all valid; lengths in cm (1 cm = 10000 um).
name: constraints_good
units: cm
designs:
  - { name: step_ladder, mesh: ../designs/chair.obj }
  - { name: chair, cages: ../designs/shelf.yaml }
pipeline:
  - { type: exporters.cages }
constraints:
  functional_stability:
    - { design: step_ladder, region: [[0, 0, 30], [60, 50, 32]], forbid: [-z, +y] }
    - design: chair
      region: [[-1.5, 0.0001, 0], [2.25, 10, 4e1]]
      forbid: [x]
  keys_stay_put: false
