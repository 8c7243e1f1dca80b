camera: {location: [0, 0, -5], look_at: [0, 0, 0]}
lights:
  - {location: [9, 9, -9]}
objects:
  - mesh2:
      vertices: [[0, 0, 0], [1, 0, 0], [1, 1, 0]]
      faces: [[0, 1, 2]]
      normal_indices: [[0, 0, 0]]
