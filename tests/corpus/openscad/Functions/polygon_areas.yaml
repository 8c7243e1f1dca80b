# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# OpenSCAD's examples/Functions/polygon_areas.scad (CC0), translated: five regular polygons
# made by a list comprehension, each with its area (the shoelace formula over the
# comprehension of its triangles' areas, cross() of 2D vectors) written below it by str().
# OpenSCAD's sin and cos take degrees (radians() here). Its recursive sum(values, s) is the
# builtin sum() (sum is a builtin name, and for the 360-gon that recursion is 360 calls
# deep, beyond --max-function-depth's default 100). The default font, Liberation Sans, is
# the file beside this one; text(size = 8) has an em of 8/0.72. The scene is 2D: gencompile
# exports solids, so it is extruded 1 unit high (the texts 1 deep), and the corpus test
# extrudes the original the same way. Written in OpenSCAD's z-up frame, then the matrix
# swapping y and z into gencompile's.
functions:
  ngon:                                 # [for (i=[0:num-1], a=i*360/num) [r*cos(a), r*sin(a)]]
    params: [num, r]
    value: "[[r*cos(radians(a)), r*sin(radians(a))] for i in range(0, num - 1) let a = i*360/num]"
  triarea: {params: [v0, v1], value: "cross(v0, v1)/2"}
  area:
    params: [vertices]
    let:
      num: len(vertices)
      areas: "[triarea(vertices[i], vertices[(i + 1) % num]) for i in range(0, num - 1)]"
    value: sum(areas)
define:
  shapeWithArea:
    params: {num: 3, r: 1}
    union:
      - linear_extrude: {height: 1, profile: {polygon: {points: "ngon(num, r)"}}}
      - text: {text: {expr: "str(round(area(ngon(num, r))))"}, font: LiberationSans-Regular.ttf,
               size: 8/0.72, depth: 1, halign: center}
        translate: [0, -20, 0]
        material: Cyan
objects:
  - text: {text: "Areas:", font: LiberationSans-Regular.ttf, size: 8/0.72, depth: 1,
           halign: center}
    translate: [0, 20, 0]
    material: Red
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
  - shapeWithArea: {num: 3, r: 10}
    translate: [-44, 0, 0]
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
  - shapeWithArea: {num: 4, r: 10}
    translate: [-22, 0, 0]
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
  - shapeWithArea: {num: 6, r: 10}
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
  - shapeWithArea: {num: 10, r: 10}
    translate: [22, 0, 0]
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
  - shapeWithArea: {num: 360, r: 10}
    translate: [44, 0, 0]
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
