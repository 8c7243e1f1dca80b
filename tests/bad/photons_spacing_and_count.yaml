settings:
  photons: {spacing: 0.1, count: 1000}
objects: []
