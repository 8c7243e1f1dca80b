functions:
  fac: {params: [n], value: n}
objects:
  - sphere: {radius: 'fact(3)'}
