name: unknown_keys
sed: 3
designs:
  - { name: chair, mesh: designs/chair.obj, scale: 2 }
pipeline:
  - id: cages
    type: cage_fitters.plane_grid
    options:
      plane_tolerence: 0.5
      colour: red
