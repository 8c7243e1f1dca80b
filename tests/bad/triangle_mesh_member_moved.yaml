camera: {location: [0, 0, -5], look_at: [0, 0, 0]}
lights:
  - {location: [9, 9, -9]}
objects:
  - triangle_mesh:
      triangles:
        - triangle: {corner1: [0, 0, 0], corner2: [1, 0, 0], corner3: [0, 1, 0]}
          translate: [1, 0, 0]
