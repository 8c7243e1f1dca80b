environment:
  fog: {distance: 5, color: White, turbulence: 0.5, octaves: 11}
objects: []
