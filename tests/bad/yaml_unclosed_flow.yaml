objects:
  - sphere: {radius: 1
