camera: {location: [0, 0, -5], look_at: [0, 0, 0]}
lights:
  - {location: [9, 9, -9]}
objects:
  - cone: {base: 0, base_radius: 1, cap: [0, 1, 0]}
