# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# OpenSCAD's examples/Old/example006.scad (CC0), translated: written in OpenSCAD's z-up
# frame, then the matrix swapping y and z into gencompile's frame (the STL swaps back).
# rotate(i[0], [0, 0, 1]) rotate(i[1], [1, 0, 0]) is rotate: [i[1], 0, i[0]] (x, then z).
params: {s: 100, r: 10}
define:
  rounded_cube:                         # rounded_cube(s, r, center = true)
    hull:
      - repeat: {i: {from: 0, to: 1}, j: {from: 0, to: 1}, k: {from: 0, to: 1}}
        sphere: {center: [r + i*(s - 2*r), r + j*(s - 2*r), r + k*(s - 2*r)], radius: r}
    translate: -s/2
  hole:                                 # translate([0, -50, 0]) translate([a, 0, b]) sphere(10)
    params: [a, b]
    sphere: {center: [a, -50, b], radius: 10}
  example006:
    difference:
      - rounded_cube:
      - union:
          - hole: {a: 0, b: 0}
          - union:
              - hole: {a: -20, b: -20}
              - hole: {a: 20, b: 20}
            rotate: [0, 0, 90]
          - union:
              - hole: {a: -20, b: -25}
              - hole: {a: -20, b: 0}
              - hole: {a: -20, b: 25}
              - hole: {a: 20, b: -25}
              - hole: {a: 20, b: 0}
              - hole: {a: 20, b: 25}
            rotate: [0, 0, 180]
          - union:
              - hole: {a: 0, b: 0}
              - hole: {a: -25, b: -25}
              - hole: {a: 25, b: -25}
              - hole: {a: -25, b: 25}
              - hole: {a: 25, b: 25}
            rotate: [0, 0, 270]
          - union:
              - hole: {a: -25, b: -25}
              - hole: {a: 0, b: 0}
              - hole: {a: 25, b: 25}
            rotate: [90, 0, 0]
          - union:
              - hole: {a: -25, b: -25}
              - hole: {a: 25, b: -25}
              - hole: {a: -25, b: 25}
              - hole: {a: 25, b: 25}
            rotate: [-90, 0, 0]
objects:
  - example006:
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
