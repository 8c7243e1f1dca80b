params: {a: [1, [1, 2, 3]]}
objects:
  - repeat: {i: a}
    sphere: {radius: 1}
