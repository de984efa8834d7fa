# Extensible cupboards of tileable parts (paper section 7, Fig. 14): the same three unique parts
# (shelf, side, back) build every layout below, each locked by one key per column, its top shelf.
# Layouts are drawn top row first; a character is a cell, '.' an empty unit.
name: cupboards
seed: 1
units: mm
pipeline:
  - id: cupboards
    type: generators.cupboard
    options:
      unit: [400, 400]
      depth: 300
      thickness: 18
      designs:
        - { name: wide, layout: ["ABCD"] }
        - { name: square, layout: ["AB", "CD"] }
        - name: ell
          layout: |
            A..
            BCD
        - name: tower
          layout: |
            A
            B
            C
            D
        - name: steps
          layout: |
            A..
            BC.
            DEF
  - { id: plan, type: interlocking.tiled }
  - { id: meshes, type: exporters.meshes }
  - { id: cutlist, type: exporters.cutlist }
  - { id: instructions, type: exporters.instructions }
  - { id: export_cages, type: exporters.cages }
  - { id: report, type: exporters.decomposition }
  - { id: pictures, type: exporters.pictures }
  - { id: gltf, type: exporters.gltf }
  - { id: print, type: exporters.3mf }
  - { id: viewer, type: exporters.viewer }
