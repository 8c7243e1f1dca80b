camera: {location: [0, 0, -5], look_at: [0, 0, 0]}
lights:
  - {location: [9, 9, -9]}
objects:
  - sphere: {radius: 1}
    material: {finish: {diffuse: [0.6, Red]}}
