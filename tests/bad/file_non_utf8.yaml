objects:
  - sphere: {radius: 1}  # café
