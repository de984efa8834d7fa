# The tiny fixture through the real pipeline, with non-default exporter options.
name: tiny_cages
designs:
  - { name: tiny, cages: tiny.yaml }
pipeline:
  - { id: cages, type: cage_fitters.yaml }
  - { id: out, type: exporters.cages, options: { obj_faces: triangles } }
