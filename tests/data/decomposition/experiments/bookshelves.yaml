# four BOOKSHELVES (Fig. 11, 17) as cage files, co-decomposed (paper Table 1: #C 8).
# Run: rif run tests/data/decomposition/experiments/bookshelves.yaml -o out/bookshelves
name: bookshelves
seed: 1
units: mm
designs:
  - { name: bookshelf_1, cages: ../bookshelf_1.yaml }
  - { name: bookshelf_2, cages: ../bookshelf_2.yaml }
  - { name: bookshelf_3, cages: ../bookshelf_3.yaml }
  - { name: bookshelf_4, cages: ../bookshelf_4.yaml }
pipeline:
  - { id: cages,  type: cage_fitters.yaml }
  - { id: decomp, type: decomposers.bipartite }
  - { id: report, type: exporters.decomposition }
