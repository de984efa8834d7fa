# SHOE RACK and LAUNDRY BOX (Fig. 19, 20) as cage files, co-decomposed (paper Table 1: #C 10).
# Run: rif run tests/data/decomposition/experiments/shoe_rack_laundry_box.yaml -o out/shoe_rack_laundry_box
name: shoe_rack_laundry_box
seed: 1
units: mm
designs:
  - { name: shoe_rack, cages: ../shoe_rack.yaml }
  - { name: laundry_box, cages: ../laundry_box.yaml }
pipeline:
  - { id: cages,  type: cage_fitters.yaml }
  - { id: decomp, type: decomposers.bipartite }
  - { id: report, type: exporters.decomposition }
