# LADDER, STOOL and HAND TRUCK (Fig. 1) from the design meshes (configs/designs/*.obj): cages fitted by
# cage_fitters.plane_grid, then co-decomposed (paper Table 1: #C 11).
# Run: rif run tests/data/decomposition/experiments/meshes/ladder_stool_truck.yaml -o out/ladder_stool_truck
name: ladder_stool_truck_meshes
seed: 1
units: mm
designs:
  - { name: ladder, mesh: ../../../../../configs/designs/ladder.obj }
  - { name: stool, mesh: ../../../../../configs/designs/stool.obj }
  - { name: hand_truck, mesh: ../../../../../configs/designs/hand_truck.obj }
pipeline:
  - { id: cages,  type: cage_fitters.plane_grid }
  - { id: decomp, type: decomposers.bipartite }
  - { id: report, type: exporters.decomposition }
