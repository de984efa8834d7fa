# The single-key interlocking box of the paper's section 7 (Fig. 15, left): one cell of tileable
# boards, made of three unique parts (a shelf used as bottom and top, a side used left and
# right, a back), locked by one key, the top. The certificate windows are planned with it, so the
# same three parts also tile into cupboards of any size (README, "Extensible cupboards").
# Model scale, laser cut as the paper's was: 6 mm parts as four stacked 1.5 mm sheets, three
# unique contours.
name: basic_box
seed: 1
units: mm
pipeline:
  - id: cupboards
    type: generators.cupboard
    options:
      unit: [120, 120]
      depth: 90
      thickness: 6
      designs:
        - { name: box, layout: ["A"] }
  - { id: plan, type: interlocking.tiled }
  - { id: meshes, type: exporters.meshes }
  - { id: cutlist, type: exporters.cutlist }
  - { id: laser, type: exporters.laser, options: { thickness: 1.5 } }
  - { id: instructions, type: exporters.instructions }
  - { id: export_cages, type: exporters.cages }
  - { id: report, type: exporters.decomposition }
  - { id: pictures, type: exporters.pictures }
  - { id: gltf, type: exporters.gltf }
  - { id: print, type: exporters.3mf }
  - { id: viewer, type: exporters.viewer }
