camera: {location: [0, 0, -5], look_at: [0, 0, 0]}
lights:
  - {location: [9, 9, -9]}
objects:
  - sphere: {center: [1e300, 0, 0], radius: 1}
    scale: 1e10
