environment:
  rainbow: {direction: z, angle: 42, width: 0, distance: 100, color_map: [[0, Red], [1, Blue]]}
objects: []
