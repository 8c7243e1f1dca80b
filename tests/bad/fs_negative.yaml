camera: {location: [0, 0, -5], look_at: [0, 0, 0]}
lights:
  - {location: [9, 9, -9]}
objects:
  - cylinder: {base: 0, cap: [0, 1, 0], radius: 1}
    fs: -1
