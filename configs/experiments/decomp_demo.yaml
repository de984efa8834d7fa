# cages_demo plus co-decomposition: the STEP LADDER and CHAIR of the paper (Fig. 3) given as
# hand-made cages, co-decomposed on dynamic bipartite graphs (paper section 4) and reported.
# Run: rif run configs/experiments/decomp_demo.yaml -o out/decomp_demo
#   out/decomp_demo/decomposition.yaml   parts, per-design cage -> part tables, unmatched cages
#   out/decomp_demo/decomposition.md     the same as a readable summary
name: decomp_demo
description: "STEP LADDER and CHAIR (paper Fig. 3) as hand-made cages, co-decomposed"
seed: 1
units: mm
designs:
  - { name: step_ladder, cages: ../cages/step_ladder.yaml }
  - { name: chair,       cages: ../cages/chair.yaml }
pipeline:
  - { id: cages,  type: cage_fitters.yaml, options: { require_connected: true } }
  - { id: decomp, type: decomposers.bipartite, options: { alpha: 0.2, sigma: 0.85, runs: 32, keep: 10 } }
  - { id: out,    type: exporters.cages }
  - { id: report, type: exporters.decomposition }
