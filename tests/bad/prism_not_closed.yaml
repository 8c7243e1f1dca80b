camera: {location: [0, 0, -5], look_at: [0, 0, 0]}
lights:
  - {location: [9, 9, -9]}
objects:
  - prism: {height1: 0, height2: 1, spline: cubic,
            points: [[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]]}
