camera: {location: [0, 0, -5], look_at: [0, 0, 0]}
lights:
  - {location: [9, 9, -9]}
objects:
  - sor: {points: [[0, 0], [1, 1], [1, 0.5], [0, 2]]}
