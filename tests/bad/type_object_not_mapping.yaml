objects:
  - 5
