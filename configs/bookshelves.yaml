# BOOKSHELF 1-4 (paper Table 1: #C 8).
# Designs are single watertight meshes (configs/designs/, made by tools/designs from the specs).
name: bookshelves
seed: 1
units: mm
designs:
  - { name: bookshelf_1, mesh: designs/bookshelf_1.obj }
  - { name: bookshelf_2, mesh: designs/bookshelf_2.obj }
  - { name: bookshelf_3, mesh: designs/bookshelf_3.obj }
  - { name: bookshelf_4, mesh: designs/bookshelf_4.obj }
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
