camera: {location: [0, 0, -5], look_at: [0, 0, 0]}
lights:
  - {location: [9, 9, -9]}
objects:
  - repeat: {t: {from: 1, to: 1000000}}
    sphere: {radius: 0.3}
    material: {pigment: {pattern: bozo, turbulence: t, color_map: [[0, Red], [1, Blue]]}}
