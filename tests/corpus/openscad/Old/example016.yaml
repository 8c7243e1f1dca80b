# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# OpenSCAD's examples/Old/example016.scad (CC0), translated: a block cut on its four
# sides by the imported example016.stl. Written in OpenSCAD's z-up frame, then the matrix
# swapping y and z into gencompile's frame (the STL writer swaps them back). gencompile
# reads an STL z up into its own frame, so the imported mesh takes the same swap to stand
# in OpenSCAD's frame with the rest.
define:
  centred_cube:                         # cube(size, center = true)
    params: [size]
    box: {corner1: -size/2, corner2: size/2}
  blk2:
    difference:
      - centred_cube: {size: [60, 28, 14]}
        translate: [0, 0, 7.5]
      - centred_cube: {size: [8, 32, 32]}
  chop:
    mesh: {file: example016.stl}
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
    translate: [-18, 0, 0]
  example016:
    difference:
      - centred_cube: {size: [65, 28, 28]}
      - repeat: {alpha: {from: 0, to: 270, step: 90}}
        difference:
          - blk2:
          - chop:
        rotate: [alpha, 0, 0]
objects:
  - example016:
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
