camera: {location: [0, 0, -5], look_at: [0, 0, 0]}
lights:
  - {location: [9, 9, -9]}
objects:
  - plane: {normal: y}
    material: {pigment: {pattern: checker, color_map: [[0, Red], [0.5, Blue], [1, Green]]}}
