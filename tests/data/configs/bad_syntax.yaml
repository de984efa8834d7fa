name: syntax
designs:
  - { name: chair, mesh: designs/chair.obj
pipeline:
  - { id: cages, type: cage_fitters.plane_grid }
