# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# OpenSCAD's examples/Advanced/surface_image.scad (CC0, Torsten Paul), translated: three
# sections of the surface of surface_image.png (beside this file), at heights 30, 60 and
# 90, each extruded 2, 4 and 6 high and coloured [a/6 + 0.5, 0, 0]. Written in OpenSCAD's
# z-up frame, then the matrix swapping y and z into gencompile's frame (the STL writer
# swaps them back).
objects:
  - union:
      - repeat: {a: [1, 2, 3]}
        linear_extrude:
          height: 2*a
          profile:
            projection:
              cut: true
              child:
                surface: {file: surface_image.png, center: true}
                translate: [0, 0, -30*a]
        material: {pigment: {color: [a/6 + 0.5, 0, 0]}}
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
