functions:
  sin: {params: [n], value: n}
objects: []
