# Values of the right type but outside the plugins' constraints.
name: out_of_range
designs:
  - { name: chair, mesh: designs/chair.obj }
pipeline:
  - { id: pre, type: cage_fitters.yaml }
  - id: cages
    type: cage_fitters.plane_grid
    options:
      plane_tolerance: 0.5
      directions: [+x, -z, up]
      mode: mesh
      min_thickness: -1
  - id: decomp
    type: decomposers.bipartite
    options: { alpha: 1.5, runs: 0, keep: 10 }
