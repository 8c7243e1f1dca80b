# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# OpenSCAD's examples/Basics/LetterBlock.scad (CC0), translated: a block with the letter
# M cut into it. OpenSCAD asks for "Bitstream Vera Sans", which fontconfig gives as DejaVu
# Sans (its successor; DejaVuSans.ttf beside this file is that font, under its free
# licence). OpenSCAD's text(size = s) has an em of s/0.72 (FreeType at 100 dpi): the
# letter's volume agrees to 0.005%. Its place does not quite: gencompile lays text out as
# POV-Ray does, the first glyph's outline from x = 0 (OpenSCAD keeps the glyph's left
# side bearing), and OpenSCAD 2021 centres by 1000/1024 of the half advance and height;
# measured, the letter stands 1.8 units (of 30) left of OpenSCAD's and 0.26 below.
# Volume and bounds agree.
# Written in OpenSCAD's z-up frame, then the matrix swapping y and z into gencompile's
# frame (the STL writer swaps them back).
params:
  size: 30
define:
  LetterBlock:
    params: [size]                      # the letter, "M", is written in (a string argument)
    difference:
      - box: {corner1: "[-size/2, -size/2, 0]", corner2: "[size/2, size/2, size/2]"}
      - text: {text: M, font: DejaVuSans.ttf, size: size*22/30/0.72, depth: size,
               halign: center, valign: center}
        translate: [0, 0, size/6]
objects:
  - LetterBlock: {size: size}
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
