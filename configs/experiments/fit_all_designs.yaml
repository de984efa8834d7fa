# Cage fitting only: every shipped design through cage_fitters.plane_grid, written out as
# cages (YAML + OBJ) and semantics. Run: rif run configs/experiments/fit_all_designs.yaml -o out/fit
name: fit_all_designs
seed: 1
units: mm
designs:
  - { name: bed,          mesh: ../designs/bed.obj }
  - { name: bookshelf,    mesh: ../designs/bookshelf.obj }
  - { name: bookshelf_1,  mesh: ../designs/bookshelf_1.obj }
  - { name: bookshelf_2,  mesh: ../designs/bookshelf_2.obj }
  - { name: bookshelf_3,  mesh: ../designs/bookshelf_3.obj }
  - { name: bookshelf_4,  mesh: ../designs/bookshelf_4.obj }
  - { name: chair,        mesh: ../designs/chair.obj }
  - { name: chair_1,      mesh: ../designs/chair_1.obj }
  - { name: chair_2,      mesh: ../designs/chair_2.obj }
  - { name: cot,          mesh: ../designs/cot.obj }
  - { name: desk,         mesh: ../designs/desk.obj }
  - { name: hand_truck,   mesh: ../designs/hand_truck.obj }
  - { name: ladder,       mesh: ../designs/ladder.obj }
  - { name: laundry_box,  mesh: ../designs/laundry_box.obj }
  - { name: office_box_1, mesh: ../designs/office_box_1.obj }
  - { name: office_box_2, mesh: ../designs/office_box_2.obj }
  - { name: office_box_3, mesh: ../designs/office_box_3.obj }
  - { name: shoe_rack,    mesh: ../designs/shoe_rack.obj }
  - { name: step_ladder,  mesh: ../designs/step_ladder.obj }
  - { name: stool,        mesh: ../designs/stool.obj }
  - { name: table,        mesh: ../designs/table.obj }
pipeline:
  - { id: cages, type: cage_fitters.plane_grid }
  - { id: out, type: exporters.cages }
