# No constraints at all: no rules, keys_stay_put defaults to true.
name: constraints_absent
units: mm
designs:
  - { name: chair, mesh: ../designs/chair.obj }
pipeline:
  - { type: exporters.cages }
