name: duplicate_ids
designs:
  - { name: chair, mesh: designs/chair.obj }
  - { name: chair, mesh: designs/chair.obj }
pipeline:
  - { id: cages, type: cage_fitters.plane_grid }
  - { id: cages, type: cage_fitters.yaml }
  - { type: exporters.cages }
  - { type: exporters.cages }
