# BED, COT and DESK (paper Table 1: #C 11).
# Designs are single watertight meshes (configs/designs/, made by tools/designs from the specs).
name: bed_cot_desk
seed: 1
units: mm
designs:
  - { name: bed,  mesh: designs/bed.obj }
  - { name: cot,  mesh: designs/cot.obj }
  - { name: desk, mesh: designs/desk.obj }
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
