name: missing_design
designs:
  - { name: chair, mesh: designs/chair.obj }
  - name: table
    mesh: designs/missing_table.obj
  - { name: shelf, cages: designs/nowhere.yaml }
pipeline:
  - { id: cages, type: cage_fitters.plane_grid }
