name: wrong_types
seed: -3
units: km
designs:
  - { name: chair, mesh: designs/chair.obj }
pipeline:
  - { id: cages, type: cage_fitters.plane_grid, options: { merge: yes } }
  - id: decomp
    type: decomposers.bipartite
    options:
      alpha: abc
      runs: 1.5
      keep: "10"
