objects:
  - sphere: {radius: 'sin(1}
