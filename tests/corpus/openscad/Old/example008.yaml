# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# OpenSCAD's examples/Old/example008.scad (CC0, Clifford Wolf and Marius Kintel),
# translated: the letters G, E and B of example008.dxf extruded along three axes and
# intersected, minus the intersection of two extrudes of the layer X. Written in
# OpenSCAD's z-up frame, then the matrix swapping y and z into gencompile's frame (the STL
# writer swaps them back). OpenSCAD applies the innermost transform first; a mapping here
# applies its transforms in the order written.
objects:
  - difference:
      - intersection:
          - linear_extrude:
              height: 50
              profile: {dxf: {file: example008.dxf, layer: G}}
            translate: [-25, -25, -25]
          - linear_extrude:
              height: 50
              profile: {dxf: {file: example008.dxf, layer: E}}
            translate: [-25, -125, -25]
            rotate: [90, 0, 0]
          - linear_extrude:
              height: 50
              profile: {dxf: {file: example008.dxf, layer: B}}
            translate: [-125, -125, -25]
            rotate: [0, 90, 0]
      - intersection:
          - linear_extrude:
              height: 52
              profile: {dxf: {file: example008.dxf, layer: X}}
            translate: [-125, -25, -26]
          - linear_extrude:
              height: 52
              profile: {dxf: {file: example008.dxf, layer: X}}
            translate: [-125, -25, -26]
            rotate: [0, 90, 0]
    matrix: [1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0]
