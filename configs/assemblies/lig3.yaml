# The 3-part local interlocking group of Fu et al. 2015 (paper section 3): A and B stand side by
# side, the key K lies on both. K lifts off both along +z; relative to B, A slides only along -y.
# `rif analyze` finds K as the only key, the assembly interlocking, and the plan K +z, A -y.
name: lig3
units: mm
parts:
  - { name: K, box: [[0, 0, 10], [20, 10, 20]] }
  - { name: A, box: [[0, 0, 0], [10, 10, 10]] }
  - { name: B, min: [10, 0, 0], size: [10, 10, 10] }
joints:
  - { a: K, b: A, free: +z }
  - { a: K, b: B, free: +z }
  - { a: A, b: B, free: -y }
keys: [K]
