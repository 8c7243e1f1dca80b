# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# OpenSCAD's examples/Advanced/assert.scad (CC0), translated: a function and a module
# with defaults. OpenSCAD's assert() checks become `if` conditions on the parts they
# guard (gencompile has no assert message yet); every call here passes them, as there.
# Written in OpenSCAD's z-up frame, then the matrix swapping y and z into gencompile's.
functions:
  size: {params: [x], value: x}             # assert(x % 2 == 0, "Size must be an even number") x
define:
  ring:                                     # module ring(r = 10, cnt = 3, s = 6)
    params: {r: 10, cnt: 3, s: 6}
    if: r >= 10 && cnt >= 3 && cnt <= 20 && size(s) % 2 == 0
    then:
      repeat: {a: {from: 0, to: cnt - 1}}
      let: {h: size(s)/2}
      box: {corner1: "[r - h, -h, -h]", corner2: "[r + h, h, h]"}   # translate([r, 0, 0]) cube(size(s), center = true)
      rotate: [0, 0, a*360/cnt]
objects:
  - ring: {r: 10, cnt: 3, s: 4}
    material: Red
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
  - ring: {r: 25, cnt: 9, s: 6}
    material: Green
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
  - ring: {r: 40, cnt: 20, s: 8}
    material: Blue
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
