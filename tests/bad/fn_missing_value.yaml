functions:
  f: {params: [n]}
objects: []
