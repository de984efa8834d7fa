# BED, COT and DESK (Fig. 13a) as cage files, co-decomposed (paper Table 1: #C 11).
# Run: rif run tests/data/decomposition/experiments/bed_cot_desk.yaml -o out/bed_cot_desk
name: bed_cot_desk
seed: 1
units: mm
designs:
  - { name: bed, cages: ../bed.yaml }
  - { name: cot, cages: ../cot.yaml }
  - { name: desk, cages: ../desk.yaml }
pipeline:
  - { id: cages,  type: cage_fitters.yaml }
  - { id: decomp, type: decomposers.bipartite }
  - { id: report, type: exporters.decomposition }
