# four BOOKSHELVES (Fig. 11, 17) from the design meshes (configs/designs/*.obj): cages fitted by
# cage_fitters.plane_grid, then co-decomposed (paper Table 1: #C 8).
# Run: rif run tests/data/decomposition/experiments/meshes/bookshelves.yaml -o out/bookshelves
name: bookshelves_meshes
seed: 1
units: mm
designs:
  - { name: bookshelf_1, mesh: ../../../../../configs/designs/bookshelf_1.obj }
  - { name: bookshelf_2, mesh: ../../../../../configs/designs/bookshelf_2.obj }
  - { name: bookshelf_3, mesh: ../../../../../configs/designs/bookshelf_3.obj }
  - { name: bookshelf_4, mesh: ../../../../../configs/designs/bookshelf_4.obj }
pipeline:
  - { id: cages,  type: cage_fitters.plane_grid }
  - { id: decomp, type: decomposers.bipartite }
  - { id: report, type: exporters.decomposition }
