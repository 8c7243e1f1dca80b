camera: {location: [0, 0, -5], look_at: [0, 0, 0]}
lights:
  - {location: [9, 9, -9]}
objects:
  - sphere: {radius: 1}
    material: {pigment: {pattern: bozo, mortar: 0.1, color_map: [[0, Red], [1, Blue]]}}
