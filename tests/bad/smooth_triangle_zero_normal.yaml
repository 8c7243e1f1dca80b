camera: {location: [0, 0, -5], look_at: [0, 0, 0]}
lights:
  - {location: [9, 9, -9]}
objects:
  - smooth_triangle: {corner1: [0, 0, 0], normal1: [0, 0, 1],
      corner2: [1, 0, 0], normal2: [0, 0, 0], corner3: [0, 1, 0], normal3: z}
