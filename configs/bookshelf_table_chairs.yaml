# BOOKSHELF, TABLE and two CHAIRs (paper Table 1: #C 16).
# Designs are single watertight meshes (configs/designs/, made by tools/designs from the specs).
name: bookshelf_table_chairs
seed: 1
units: mm
designs:
  - { name: bookshelf, mesh: designs/bookshelf.obj }
  - { name: table,     mesh: designs/table.obj }
  - { name: chair_1,   mesh: designs/chair_1.obj }
  - { name: chair_2,   mesh: designs/chair_2.obj }
pipeline:
  - { id: cages, type: cage_fitters.plane_grid }
  # keep_alignments: false. Table 1's 16 common parts need the chairs' boards and the
  # bookshelf's resized to each other's depths, which takes them off the front and back planes
  # that all the bookshelf's boards share. Keeping every alignment (the default) gives 18.
  - { id: decomp, type: decomposers.bipartite,
      options: { together: ["table chair_1 chair_2"], keep_alignments: false } }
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
  # The table's legs each meet the top in one end-to-face joint, which frees them only downwards
  # (the batten joins the two left legs; the right ones have no second partner). Two of them are
  # therefore keys that slide down, which keys_stay_put forbids; the other three designs keep
  # their keys off -z by the plan itself.
  keys_stay_put: false
