functions:
  f: {params: [n], value: 'n / (n - 1)'}
objects:
  - sphere: {radius: 'f(1)'}
