# BOOKSHELF 1-4 (paper Table 1: #C 8).
# Designs are single watertight meshes (configs/designs/, made by tools/designs from the specs).
name: bookshelves
seed: 1
units: mm
designs:
  - { name: bookshelf_1, mesh: designs/bookshelf_1.obj }
  - { name: bookshelf_2, mesh: designs/bookshelf_2.obj }
  - { name: bookshelf_3, mesh: designs/bookshelf_3.obj }
  - { name: bookshelf_4, mesh: designs/bookshelf_4.obj }
pipeline:
  - { id: cages, type: cage_fitters.plane_grid }
  # keep_alignments: false. The mesh union fuses boards (bookshelf_3's left end is one 1000 mm
  # column of four boards; bookshelf_1's bottom runs under its sides), so Table 1's 8 common
  # parts need boards resized past the plane they share with their neighbours (bookshelf_3's
  # bottom ends 40 mm beyond its end upright). Keeping every alignment (the default) gives 10.
  - { id: decomp, type: decomposers.bipartite, options: { keep_alignments: false } }
  - { id: plan, type: interlocking.co_construction }
  # Part solids with their joints, checked by rif verify before OUT is written; a cut list and
  # assembly instructions per design.
  - { id: meshes, type: exporters.meshes }
  - { id: cutlist, type: exporters.cutlist }
  - { id: instructions, type: exporters.instructions }
  # Pictures of each design, a glTF file per design, the parts laid out for a 3D printer, and the
  # browser viewer (after the cut list, whose rows it shows).
  - { id: pictures, type: exporters.pictures }
  - { id: gltf, type: exporters.gltf }
  - { id: print, type: exporters.3mf }
  - { id: viewer, type: exporters.viewer }
  - { id: export_cages, type: exporters.cages }
  - { id: report, type: exporters.decomposition }
