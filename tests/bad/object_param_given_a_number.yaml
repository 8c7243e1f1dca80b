define:
  T:
    params: [S]
    S:
    rotate: 90*x
camera: {location: [0, 0, -5], look_at: [0, 0, 0]}
lights:
  - {location: [9, 9, -9]}
objects:
  - T: {S: 3}
