# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# OpenSCAD's examples/Parametric/sign.scad (CC0), translated: an oval tray with two lines
# of text standing in it. OpenSCAD's default font is fontconfig's "Liberation Sans"
# (LiberationSans-Regular.ttf beside this file, under its free licence); text() of the
# default size 10 has an em of 10/0.72. Written in OpenSCAD's z-up frame, then the matrix
# swapping y and z into gencompile's frame (the STL writer swaps them back).
params:
  radius: 80
  height: 2
objects:
  - union:
      - difference:
          - cylinder: {base: "[0, 0, -height]", cap: "[0, 0, height]", radius: radius}
          - cylinder: {base: "[0, 0, height - (height + 1)/2]",
                       cap: "[0, 0, height + (height + 1)/2]", radius: radius - 10}
        scale: [1, 0.5, 1]
      - text: {text: "Welcome to...", font: LiberationSans-Regular.ttf, size: 10/0.72,
               depth: height, halign: center}
        translate: [0, 4, 0]
      - text: {text: "Parametric Designs", font: LiberationSans-Regular.ttf, size: 10/0.72,
               depth: height, halign: center}
        translate: [0, -16, 0]
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
