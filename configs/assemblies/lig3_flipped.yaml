# lig3.yaml with the A-B joint flipped to -z: A now slides out downwards on its own, so K is no
# longer the only key and the assembly is not interlocking with the key K it declares.
name: lig3_flipped
units: mm
parts:
  - { name: K, box: [[0, 0, 10], [20, 10, 20]] }
  - { name: A, box: [[0, 0, 0], [10, 10, 10]] }
  - { name: B, box: [[10, 0, 0], [20, 10, 10]] }
joints:
  - { a: K, b: A, free: +z }
  - { a: K, b: B, free: +z }
  - { a: A, b: B, free: -z }
keys: [K]
