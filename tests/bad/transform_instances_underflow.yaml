camera: {location: [0, 0, -5], look_at: [0, 0, 0]}
lights:
  - {location: [9, 9, -9]}
objects:
  - union:
      - repeat: {i: {from: 1, to: 3}}
        sphere: {radius: 1}
        scale: '10^(-100*i)'
    scale: 1e-100
