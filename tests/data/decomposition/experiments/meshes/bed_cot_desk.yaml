# BED, COT and DESK (Fig. 13a) from the design meshes (configs/designs/*.obj): cages fitted by
# cage_fitters.plane_grid, then co-decomposed (paper Table 1: #C 11).
# Run: rif run tests/data/decomposition/experiments/meshes/bed_cot_desk.yaml -o out/bed_cot_desk
name: bed_cot_desk_meshes
seed: 1
units: mm
designs:
  - { name: bed, mesh: ../../../../../configs/designs/bed.obj }
  - { name: cot, mesh: ../../../../../configs/designs/cot.obj }
  - { name: desk, mesh: ../../../../../configs/designs/desk.obj }
pipeline:
  - { id: cages,  type: cage_fitters.plane_grid }
  - { id: decomp, type: decomposers.bipartite }
  - { id: report, type: exporters.decomposition }
