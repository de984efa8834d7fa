# three OFFICE BOXES (Fig. 16, 18) from the design meshes (configs/designs/*.obj): cages fitted by
# cage_fitters.plane_grid, then co-decomposed (paper Table 1: #C 11).
# Run: rif run tests/data/decomposition/experiments/meshes/office_boxes.yaml -o out/office_boxes
name: office_boxes_meshes
seed: 1
units: mm
designs:
  - { name: office_box_1, mesh: ../../../../../configs/designs/office_box_1.obj }
  - { name: office_box_2, mesh: ../../../../../configs/designs/office_box_2.obj }
  - { name: office_box_3, mesh: ../../../../../configs/designs/office_box_3.obj }
pipeline:
  - { id: cages,  type: cage_fitters.plane_grid }
  - { id: decomp, type: decomposers.bipartite }
  - { id: report, type: exporters.decomposition }
