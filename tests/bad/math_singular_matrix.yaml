camera: {location: [0, 0, -5], look_at: [0, 0, 0]}
lights:
  - {location: [9, 9, -9]}
objects:
  - intersection:
      - sphere: {radius: 1}
      - plane: {normal: y, distance: 0}
        matrix: [1, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0]
