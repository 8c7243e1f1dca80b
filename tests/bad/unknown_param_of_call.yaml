define:
  dot: {params: [r], sphere: {radius: r}}
objects:
  - dot: {rr: 1}
