# ARMOIRE (paper section 7, Fig. 15 right): an extensible, hierarchical cupboard of 65 parts
# from 7 unique parts (the paper's: 65 parts, 7 unique, 3 keys). Unit cells, cells two units
# wide and a top cell three units wide: the expanded parts (wider shelves and backs) connect
# recursively with the basic ones, whose parts also tile into any rectangle (the certificate
# windows are planned with it). The wide top shelf is its one key.
name: armoire
seed: 1
units: mm
pipeline:
  - id: cupboards
    type: generators.cupboard
    options:
      unit: [400, 300]
      depth: 300
      thickness: 18
      designs:
        - name: armoire
          layout: |
            AAA
            BCC
            DEF
            GGH
            IJK
            LMM
            NOP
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
