functions:
  f: {params: [n], value: 'f(n + 1)'}
objects:
  - sphere: {radius: 'f(1)'}
