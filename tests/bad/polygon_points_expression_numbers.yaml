objects:
  - linear_extrude:
      height: 1
      profile:
        polygon: {points: '[i for i in range(0, 3)]'}
