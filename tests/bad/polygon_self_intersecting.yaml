camera: {location: [0, 0, -5], look_at: [0, 0, 0]}
lights:
  - {location: [9, 9, -9]}
objects:
  - linear_extrude:
      height: 1
      profile:
        polygon: {points: [[0, 0], [2, 2], [2, 0], [0, 2]]}
