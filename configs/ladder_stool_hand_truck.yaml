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
constraints:
  # Paper Fig. 1: stepping pushes the ladder's rungs down and towards the wall it leans on (+y),
  # and sitting pushes the stool's seat down; none of them may be free to move that way.
  functional_stability:
    - { design: ladder, region: [[40, 0, 200], [400, 40, 1450]], forbid: [-z, +y] }
    - { design: stool,  region: [[0, 0, 800], [440, 440, 820]],  forbid: [-z] }
