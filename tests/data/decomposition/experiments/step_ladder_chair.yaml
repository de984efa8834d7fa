# STEP LADDER and CHAIR (Fig. 3, 6, 8) as cage files, co-decomposed (paper Table 1: #C 9).
# Run: rif run tests/data/decomposition/experiments/step_ladder_chair.yaml -o out/step_ladder_chair
name: step_ladder_chair
seed: 1
units: mm
designs:
  - { name: step_ladder, cages: ../step_ladder.yaml }
  - { name: chair, cages: ../chair.yaml }
pipeline:
  - { id: cages,  type: cage_fitters.yaml }
  - { id: decomp, type: decomposers.bipartite }
  - { id: report, type: exporters.decomposition }
