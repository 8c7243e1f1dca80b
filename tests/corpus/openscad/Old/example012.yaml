# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# OpenSCAD's examples/Old/example012.scad (CC0), translated: a sphere with the imported
# example012.stl (a letter block) cut out of its top. Written in OpenSCAD's z-up frame,
# then the matrix swapping y and z into gencompile's frame (the STL writer swaps them
# back); the imported mesh, read z up into gencompile's frame, takes the same swap to
# stand in OpenSCAD's frame.
objects:
  - difference:
      - sphere: {radius: 20}
      - mesh: {file: example012.stl}
        matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
        rotate: [180, 0, 180]
        translate: [-2.92, 0.5, 20]
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
