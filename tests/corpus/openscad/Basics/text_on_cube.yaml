# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# OpenSCAD's examples/Basics/text_on_cube.scad (CC0), translated: a cube with a letter
# standing out of each side and a symbol cut into the top and the bottom. The font is
# fontconfig's "Liberation Sans" (LiberationSans-Regular.ttf beside this file, under its
# free licence); OpenSCAD's text(size = s) has an em of s/0.72. letter(l) takes a string,
# which a template argument cannot be, so its six uses are written out; each text has
# its own segments: 16 ($fn = 16). Written in
# OpenSCAD's z-up frame, then the matrix swapping y and z into gencompile's frame (the
# STL writer swaps them back).
params:
  cube_size: 60
  letter_size: 50
  letter_height: 5
  o: cube_size/2 - letter_height/2
define:
  letter_C: {text: {text: C, font: LiberationSans-Regular.ttf, size: letter_size/0.72,
                    depth: letter_height, halign: center, valign: center}, segments: 16}
  letter_U: {text: {text: U, font: LiberationSans-Regular.ttf, size: letter_size/0.72,
                    depth: letter_height, halign: center, valign: center}, segments: 16}
  letter_B: {text: {text: B, font: LiberationSans-Regular.ttf, size: letter_size/0.72,
                    depth: letter_height, halign: center, valign: center}, segments: 16}
  letter_E: {text: {text: E, font: LiberationSans-Regular.ttf, size: letter_size/0.72,
                    depth: letter_height, halign: center, valign: center}, segments: 16}
  smiley: {text: {text: "\u263A", font: LiberationSans-Regular.ttf, size: letter_size/0.72,
                  depth: letter_height, halign: center, valign: center}, segments: 16}
  sun: {text: {text: "\u263C", font: LiberationSans-Regular.ttf, size: letter_size/0.72,
               depth: letter_height, halign: center, valign: center}, segments: 16}
objects:
  - difference:
      - union:
          - box: {corner1: -cube_size/2, corner2: cube_size/2}
          - letter_C:
            rotate: [90, 0, 0]
            translate: "[0, -o, 0]"
          - letter_U:
            rotate: [90, 0, 90]
            translate: "[o, 0, 0]"
          - letter_B:
            rotate: [90, 0, 180]
            translate: "[0, o, 0]"
          - letter_E:
            rotate: [90, 0, -90]
            translate: "[-o, 0, 0]"
      - smiley:
        translate: "[0, 0, o]"
      - sun:
        translate: "[0, 0, -o - letter_height]"
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
