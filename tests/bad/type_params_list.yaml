params: {p: [1, 2]}
objects:
  - sphere: {radius: p}
