# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# OpenSCAD's examples/Functions/recursion.scad (CC0), translated: a text made by str()
# from a recursive function, "6! = 720". The ternary `n == 0 ? 1 : ...` is if(); the
# default font, Liberation Sans, is the file beside this one (its free licence);
# text(size = 10) has an em of 10/0.72 (see Basics/LetterBlock.yaml). The scene is 2D:
# gencompile exports solids, so the text is 1 unit deep, and the corpus test extrudes the
# original the same way. Its place is not quite OpenSCAD's: gencompile lays text out as
# POV-Ray does, and centred, the text stands 0.95 units (of 48) left of OpenSCAD's at its
# left end and 0.06 at its right (the test allows 2% of the size for this scene).
# Written in OpenSCAD's z-up frame, then the matrix swapping y and z into gencompile's.
functions:
  factorial: {params: [n], value: "if(n == 0, 1, factorial(n - 1)*n)"}
objects:
  - text: {text: {expr: 'str("6! = ", factorial(6))'}, font: LiberationSans-Regular.ttf,
           size: 10/0.72, depth: 1, halign: center}
    material: Cyan                      # color("cyan")
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
