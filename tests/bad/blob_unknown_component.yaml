camera: {location: [0, 0, -5], look_at: [0, 0, 0]}
lights:
  - {location: [9, 9, -9]}
objects:
  - blob:
      components:
        - box: {corner1: 0, corner2: 1}
