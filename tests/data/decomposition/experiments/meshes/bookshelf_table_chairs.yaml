# BOOKSHELF, TABLE and two CHAIRs (Fig. 13b) from the design meshes (configs/designs/*.obj): cages fitted by
# cage_fitters.plane_grid, then co-decomposed (paper Table 1: #C 16).
# Run: rif run tests/data/decomposition/experiments/meshes/bookshelf_table_chairs.yaml -o out/bookshelf_table_chairs
name: bookshelf_table_chairs_meshes
seed: 1
units: mm
designs:
  - { name: bookshelf, mesh: ../../../../../configs/designs/bookshelf.obj }
  - { name: table, mesh: ../../../../../configs/designs/table.obj }
  - { name: chair_1, mesh: ../../../../../configs/designs/chair_1.obj }
  - { name: chair_2, mesh: ../../../../../configs/designs/chair_2.obj }
pipeline:
  - { id: cages,  type: cage_fitters.plane_grid }
  - { id: decomp, type: decomposers.bipartite, options: { together: ["table chair_1 chair_2"] } }
  - { id: report, type: exporters.decomposition }
