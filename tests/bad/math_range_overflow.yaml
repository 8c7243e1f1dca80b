camera: {location: [0, 0, -5], look_at: [0, 0, 0]}
lights:
  - {location: [9, 9, -9]}
objects:
  - repeat: {t: {from: -1e308, to: 1e308, count: 3}}
    sphere: {radius: 1}
