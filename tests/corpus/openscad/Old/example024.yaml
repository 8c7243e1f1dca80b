# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# OpenSCAD's examples/Old/example024.scad (CC0), translated: a Menger sponge of depth n,
# cut in half. Written in OpenSCAD's z-up frame, then the matrix swapping y and z into
# gencompile's frame (the STL writer swaps them back). OpenSCAD's trigonometry is in
# degrees, gencompile's in radians, hence degrees(atan(...)).
params:
  D: 100       # size of edge of sponge
  n: 3         # fractal depth (number of iterations)
define:
  centred_cube:                         # cube(size, center = true)
    params: [size]
    box: {corner1: -size/2, corner2: size/2}
  menger_negative:
    params: {side: 1, maxside: 1, level: 1}
    let: {l: side/3}
    union:
      - centred_cube: {size: "[maxside*1.1, l, l]"}
      - if: level > 1
        then:
          union:
            - repeat: {i: {from: -1, to: 1}, j: {from: -1, to: 1}}
              if: "i != 0 || j != 0"
              then:
                menger_negative: {side: l, maxside: maxside, level: level - 1}
                translate: "[0, i*l, j*l]"
  menger:
    difference:
      - centred_cube: {size: "[D, D, D]"}
      - repeat: {v: "[[0, 0, 0], [0, 0, 90], [0, 90, 0]]"}
        menger_negative: {side: D, maxside: D, level: n}
        rotate: v
objects:
  - difference:
      - menger:
        rotate: "[45, degrees(atan(1/sqrt(2))), 0]"
      - centred_cube: {size: "[2*D, 2*D, 2*D]"}
        translate: "[0, 0, -D]"
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
