environment:
  fog: {distance: 5, color: White, octaves: 3}
objects: []
