objects:
  - linear_extrude:
      height: 1
      profile:
        polygon: {points: [[0, 0], [1, 0], [0, 1]], paths: '[1, 2]'}
