# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# OpenSCAD's examples/Functions/functions.scad (CC0), translated: user functions, one
# giving a number and one a vector, called from generators. Written in OpenSCAD's z-up
# frame, then the matrix swapping y and z into gencompile's frame (the STL swaps back).
functions:
  f: {params: [x], value: 0.5*x + 1}                       # function f(x) = 0.5 * x + 1;
  g: {params: [x], value: "[5*x + 20, f(x)*f(x) - 50, 0]"}  # function g(x) = [...];
objects:
  - repeat: {a: {from: -100, to: 100, step: 5}}
    box: {corner1: "[a - 1, f(a) - 1, -1]", corner2: "[a + 1, f(a) + 1, 1]"}   # cube(2, center = true)
    material: Red
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
  - repeat: {a: {from: -200, to: 200, step: 10}}
    sphere: {center: g(a/8), radius: 1}
    material: Green
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
