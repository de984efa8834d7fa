# BOOKSHELF, TABLE and two CHAIRs (Fig. 13b) as cage files, co-decomposed (paper Table 1: #C 16).
# The table and both chairs stand at once (16 = 6 + 5 + 5), so they share no part: `together`.
# Run: rif run tests/data/decomposition/experiments/bookshelf_table_chairs.yaml -o out/bookshelf_table_chairs
name: bookshelf_table_chairs
seed: 1
units: mm
designs:
  - { name: bookshelf, cages: ../bookshelf.yaml }
  - { name: table, cages: ../table.yaml }
  - { name: chair_1, cages: ../chair_1.yaml }
  - { name: chair_2, cages: ../chair_2.yaml }
pipeline:
  - { id: cages,  type: cage_fitters.yaml }
  - { id: decomp, type: decomposers.bipartite, options: { together: ["table chair_1 chair_2"] } }
  - { id: report, type: exporters.decomposition }
