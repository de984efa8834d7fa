name: unknown_plugin
designs:
  - { name: chair, mesh: designs/chair.obj }
pipeline:
  - { id: cages, type: cage_fitters.foo }
  - { id: dec, type: decomposer.bipartite }
  - { id: joint, type: joints.halved }
