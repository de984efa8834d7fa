# LADDER, STOOL and HAND TRUCK (Fig. 1) as cage files, co-decomposed (paper Table 1: #C 11).
# Run: rif run tests/data/decomposition/experiments/ladder_stool_truck.yaml -o out/ladder_stool_truck
name: ladder_stool_truck
seed: 1
units: mm
designs:
  - { name: ladder, cages: ../ladder.yaml }
  - { name: stool, cages: ../stool.yaml }
  - { name: hand_truck, cages: ../hand_truck.yaml }
pipeline:
  - { id: cages,  type: cage_fitters.yaml }
  - { id: decomp, type: decomposers.bipartite }
  - { id: report, type: exporters.decomposition }
