functions:
  f: {params: [n], value: n}
objects:
  - sphere: {radius: '1 + f(1, 2)'}
