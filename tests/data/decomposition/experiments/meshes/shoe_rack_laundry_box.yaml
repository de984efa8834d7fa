# SHOE RACK and LAUNDRY BOX (Fig. 19, 20) from the design meshes (configs/designs/*.obj): cages fitted by
# cage_fitters.plane_grid, then co-decomposed (paper Table 1: #C 10).
# Run: rif run tests/data/decomposition/experiments/meshes/shoe_rack_laundry_box.yaml -o out/shoe_rack_laundry_box
name: shoe_rack_laundry_box_meshes
seed: 1
units: mm
designs:
  - { name: shoe_rack, mesh: ../../../../../configs/designs/shoe_rack.obj }
  - { name: laundry_box, mesh: ../../../../../configs/designs/laundry_box.obj }
pipeline:
  - { id: cages,  type: cage_fitters.plane_grid }
  - { id: decomp, type: decomposers.bipartite }
  - { id: report, type: exporters.decomposition }
