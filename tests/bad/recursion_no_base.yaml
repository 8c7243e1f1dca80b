define:
  t: {params: [n], t: {n: n + 1}}
objects:
  - t: {n: 0}
