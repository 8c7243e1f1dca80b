camera: {location: [0, 0, -5], look_at: [0, 0, 0]}
lights:
  - {location: [9, 9, -9]}
objects:
  - sphere: {radius: 1}
    material: {normal: {pattern: average, normal_map: [[-1, {bumps: 1}], [1, {dents: 1}]]}}
