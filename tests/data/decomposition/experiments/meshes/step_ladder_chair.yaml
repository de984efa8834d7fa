# STEP LADDER and CHAIR (Fig. 3, 6, 8) from the design meshes (configs/designs/*.obj): cages fitted by
# cage_fitters.plane_grid, then co-decomposed (paper Table 1: #C 9).
# Run: rif run tests/data/decomposition/experiments/meshes/step_ladder_chair.yaml -o out/step_ladder_chair
name: step_ladder_chair_meshes
seed: 1
units: mm
designs:
  - { name: step_ladder, mesh: ../../../../../configs/designs/step_ladder.obj }
  - { name: chair, mesh: ../../../../../configs/designs/chair.obj }
pipeline:
  - { id: cages,  type: cage_fitters.plane_grid }
  - { id: decomp, type: decomposers.bipartite }
  - { id: report, type: exporters.decomposition }
