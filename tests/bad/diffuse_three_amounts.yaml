camera: {location: [0, 0, -5], look_at: [0, 0, 0]}
lights:
  - {location: [9, 9, -9]}
objects:
  - disc: {center: [0, 0, 0], normal: [0, 0, -1], radius: 1}
    material: {finish: {diffuse: [0.6, 0.3, 0.1]}}
