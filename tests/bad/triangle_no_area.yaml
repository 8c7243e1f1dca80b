camera: {location: [0, 0, -5], look_at: [0, 0, 0]}
lights:
  - {location: [9, 9, -9]}
objects:
  - triangle: {corner1: [0, 0, 0], corner2: [1, 1, 1], corner3: [2, 2, 2]}
