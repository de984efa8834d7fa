# three OFFICE BOXES (Fig. 16, 18) as cage files, co-decomposed (paper Table 1: #C 11).
# Run: rif run tests/data/decomposition/experiments/office_boxes.yaml -o out/office_boxes
name: office_boxes
seed: 1
units: mm
designs:
  - { name: office_box_1, cages: ../office_box_1.yaml }
  - { name: office_box_2, cages: ../office_box_2.yaml }
  - { name: office_box_3, cages: ../office_box_3.yaml }
pipeline:
  - { id: cages,  type: cage_fitters.yaml }
  - { id: decomp, type: decomposers.bipartite }
  - { id: report, type: exporters.decomposition }
