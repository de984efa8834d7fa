# LADDER, STOOL and HAND TRUCK (paper Fig. 1, Table 1: #C 11).
# Designs are single watertight meshes (configs/designs/, made by tools/designs from the specs).
name: ladder_stool_hand_truck
# Seed 5: with seed 1 the co-decomposition's randomized runs pick a result whose first plans,
# once the joints are cut, lose a blocking (a dovetail tail that would stand in a part of
# another design is trimmed away). The planner's geometric check then plans again, testing each
# plan's solids: 70 plans are rejected (about 9 s) before one with keys 1, 2, 2 passes. Seed 5
# gives the same 11 common parts and keys, with a first plan that passes at once.
seed: 5
units: mm
designs:
  - { name: ladder,     mesh: designs/ladder.obj }
  - { name: stool,      mesh: designs/stool.obj }
  - { name: hand_truck, mesh: designs/hand_truck.obj }
pipeline:
  - { id: cages, type: cage_fitters.plane_grid }
  - { id: decomp, type: decomposers.bipartite }
  - { id: plan, type: interlocking.co_construction }
  # Part solids with their joints, checked by rif verify before OUT is written; a cut list and
  # assembly instructions per design.
  - { id: meshes, type: exporters.meshes }
  - { id: cutlist, type: exporters.cutlist }
  - { id: instructions, type: exporters.instructions }
  # Pictures of each design, a glTF file per design, the parts laid out for a 3D printer, and the
  # browser viewer (after the cut list, whose rows it shows).
  - { id: pictures, type: exporters.pictures }
  - { id: gltf, type: exporters.gltf }
  - { id: print, type: exporters.3mf }
  - { id: viewer, type: exporters.viewer }
  - { id: export_cages, type: exporters.cages }
  - { id: report, type: exporters.decomposition }
constraints:
  # Paper Fig. 1: stepping pushes the ladder's rungs down and towards the wall it leans on (+y),
  # and sitting pushes the stool's seat down; none of them may be free to move that way.
  functional_stability:
    - { design: ladder, region: [[40, 0, 200], [400, 40, 1450]], forbid: [-z, +y] }
    - { design: stool,  region: [[0, 0, 800], [440, 440, 820]],  forbid: [-z] }
