params: {r: [1, 2]}
objects:
  - sphere: {radius: 'r[2]'}
