define:
  T:
    params: [S]
    S: {radius: 1}
camera: {location: [0, 0, -5], look_at: [0, 0, 0]}
lights:
  - {location: [9, 9, -9]}
objects:
  - T: {S: {sphere: {radius: 1}}}
