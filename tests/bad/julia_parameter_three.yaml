camera: {location: [0, 0, -5], look_at: [0, 0, 0]}
lights:
  - {location: [9, 9, -9]}
objects:
  - julia_fractal: {parameter: [0.1, 0.2, 0]}
