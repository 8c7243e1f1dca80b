define:
  t: {params: [1], sphere: {radius: 1}}
objects:
  - t: {}
