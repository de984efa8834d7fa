# A valid experiment for the config and pipeline tests (test-local plugins).
name: test_good
description: "every top-level key once"
seed: 7
units: mm
designs:
  - { name: chair, mesh: designs/chair.obj }
  - { name: shelf, cages: designs/shelf.yaml }
pipeline:
  - { id: cages, type: cage_fitters.plane_grid, options: { plane_tolerance: 0.25 } }
  - id: decomp
    type: decomposers.bipartite
    options:
      alpha: 0.2
      runs: 32
  - { type: exporters.cages }
constraints:
  functional_stability:
    - { design: chair, region: [[0, 0, 300], [600, 500, 320]], forbid: [-z, +y] }
