# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# OpenSCAD's examples/Functions/list_comprehensions.scad (CC0), translated: polygons whose
# points are list comprehensions, `[for (i = [0:n-1], a = ...) p]` written
# `[p for i in range(0, n - 1) let a = ...]` (range's end is included, as OpenSCAD's and
# repeat's are). OpenSCAD's sin and cos take degrees (radians() here); the module's inner
# function v(a) becomes a function of the module's params too. The scene is 2D: gencompile exports solids, so it
# is extruded 1 unit high, and the corpus test extrudes the original the same way.
# Written in OpenSCAD's z-up frame, then the matrix swapping y and z into gencompile's.
functions:
  v:            # rounded_ngon's v(a): the corner of the polygon nearest angle a
    params: [a, num, r, rounding]
    let: {d: 360/num, w: floor((a + d/2)/d)*d}
    value: "(r - rounding)*[cos(radians(w)), sin(radians(w))]"
define:
  ngon:
    params: {num: 3, r: 1}
    polygon:
      points: "[[r*cos(radians(a)), r*sin(radians(a))] for i in range(0, num - 1) let a = i*360/num]"
  rounded_ngon:
    params: {num: 3, r: 1, rounding: 0}
    polygon:
      points: "[v(a, num, r, rounding) + rounding*[cos(radians(a)), sin(radians(a))]
                for a in range(0, 360 - 1)]"
  star:
    params: {num: 3, radii: [1]}
    polygon:
      points: "[[r*cos(radians(a)), r*sin(radians(a))] for i in range(0, num - 1)
                let a = i*360/num, r = radii[i % len(radii)]]"
objects:
  - linear_extrude:
      height: 1
      profile:
        union:
          - ngon: {num: 3, r: 10}
          - ngon: {num: 6, r: 8}
            translate: [20, 0, 0]
          - ngon: {num: 10, r: 6}
            translate: [36, 0, 0]
          - rounded_ngon: {num: 3, r: 10, rounding: 5}
            translate: [0, 22, 0]
          - rounded_ngon: {num: 6, r: 8, rounding: 4}
            translate: [20, 22, 0]
          - rounded_ngon: {num: 10, r: 6, rounding: 3}
            translate: [36, 22, 0]
          - star: {num: 20, radii: [6, 10]}
            translate: [0, 44, 0]
          - star: {num: 40, radii: [6, 8, 8, 6]}
            translate: [20, 44, 0]
          - star: {num: 30, radii: [3, 4, 5, 6, 5, 4]}
            translate: [36, 44, 0]
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
