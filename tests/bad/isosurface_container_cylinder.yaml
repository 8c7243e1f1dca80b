camera: {location: [0, 0, -5], look_at: [0, 0, 0]}
lights:
  - {location: [9, 9, -9]}
objects:
  - isosurface:
      function: x
      contained_by: {cylinder: {base: 0, cap: 1, radius: 1}}
