objects:
  - sphere:
      radius: 1
     center: [0, 0, 0]
