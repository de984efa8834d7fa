# STEP LADDER and CHAIR (paper Fig. 3, Table 1: #C 9).
# Designs are single watertight meshes (configs/designs/, made by tools/designs from the specs).
name: step_ladder_chair
seed: 1
units: mm
designs:
  - { name: step_ladder, mesh: designs/step_ladder.obj }
  - { name: chair,       mesh: designs/chair.obj }
pipeline:
  - { id: cages, type: cage_fitters.plane_grid }
  - { id: decomp, type: decomposers.bipartite }
  - { id: plan, type: interlocking.co_construction }
  # Part solids with their joints, checked by rif verify before OUT is written; a cut list and
  # assembly instructions per design.
  - { id: meshes, type: exporters.meshes }
  - { id: cutlist, type: exporters.cutlist }
  - { id: instructions, type: exporters.instructions }
  - { id: export_cages, type: exporters.cages }
  - { id: report, type: exporters.decomposition }
