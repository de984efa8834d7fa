# The first runnable pipeline: the STEP LADDER and CHAIR of the paper given directly as cages,
# read by cage_fitters.yaml and written back out (YAML with contacts, and OBJ) by
# exporters.cages. Run: rif run configs/experiments/cages_demo.yaml -o out/cages_demo
name: cages_demo
description: "STEP LADDER and CHAIR (paper Fig. 3) as hand-made cages, read and exported"
seed: 1
units: mm
designs:
  - { name: step_ladder, cages: ../cages/step_ladder.yaml }
  - { name: chair,       cages: ../cages/chair.yaml }
pipeline:
  - { id: cages, type: cage_fitters.yaml, options: { require_connected: true } }
  - { id: out,   type: exporters.cages }
