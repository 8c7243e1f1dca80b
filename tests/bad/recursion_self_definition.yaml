define:
  t: {union: [{t: }]}
objects:
  - t:
