params: {a: [1, [1, 2, 3]]}
objects:
  - sphere: {radius: 'sum(a)'}
