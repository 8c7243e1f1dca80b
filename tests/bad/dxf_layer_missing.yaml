camera: {location: [0, 0, -5], look_at: [0, 0, 0]}
lights:
  - {location: [9, 9, -9]}
objects:
  - linear_extrude:
      height: 1
      profile: {dxf: {file: dxf_layer_missing.dxf, layer: cat}}
