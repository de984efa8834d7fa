# LADDER, STOOL and HAND TRUCK (paper Fig. 1, Table 1: #C 11).
# Designs are single watertight meshes (configs/designs/, made by tools/designs from the specs).
name: ladder_stool_hand_truck
seed: 1
units: mm
designs:
  - { name: ladder,     mesh: designs/ladder.obj }
  - { name: stool,      mesh: designs/stool.obj }
  - { name: hand_truck, mesh: designs/hand_truck.obj }
pipeline:
  - { id: cages, type: cage_fitters.plane_grid }
  - { id: decomp, type: decomposers.bipartite }
  - { id: plan, type: interlocking.co_construction }
  - { id: export_cages, type: exporters.cages }
  - { id: report, type: exporters.decomposition }
