camera: {location: [0, 0, -5], look_at: [0, 0, 0]}
lights:
  - {location: [9, 9, -9]}
objects:
  - repeat: {"t\n": {from: 0, to: 1}}
    sphere: {radius: 1}
