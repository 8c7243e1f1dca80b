camera: {location: [0, 0, -5], look_at: [0, 0, 0]}
lights:
  - {location: [9, 9, -9]}
objects:
  - repeat: {i: {from: 0, to: 1e6}, j: {from: 0, to: 1e6}}
    sphere: {radius: 1}
