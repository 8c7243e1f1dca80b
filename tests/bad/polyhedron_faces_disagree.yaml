camera: {location: [0, 0, -5], look_at: [0, 0, 0]}
lights:
  - {location: [9, 9, -9]}
objects:
  - polyhedron:
      points: [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]
      faces: [[0, 1, 2], [0, 1, 3], [0, 3, 2], [1, 2, 3]]
