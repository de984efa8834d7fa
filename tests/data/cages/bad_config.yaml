# An experiment that rif validate must reject: a design given as a mesh and a cage file with
# overlapping cages, both reported at once with their places.
name: bad_cages
designs:
  - { name: tiny,    cages: tiny.yaml }
  - { name: lamp,    mesh: mesh.obj }
  - { name: overlap, cages: bad_overlap.yaml }
pipeline:
  - { type: cage_fitters.yaml }
  - { type: exporters.cages }
