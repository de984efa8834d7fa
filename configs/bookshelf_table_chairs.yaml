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
  - { id: decomp, type: decomposers.bipartite, options: { together: ["table chair_1 chair_2"] } }
  - { id: export_cages, type: exporters.cages }
  - { id: report, type: exporters.decomposition }
