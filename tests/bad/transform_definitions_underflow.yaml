define:
  d0: {sphere: {radius: 1}}
  d1:
    d0:
    scale: 1e-40
  d2:
    d1:
    scale: 1e-40
  d3:
    d2:
    scale: 1e-40
  d4:
    d3:
    scale: 1e-40
  d5:
    d4:
    scale: 1e-40
  d6:
    d5:
    scale: 1e-40
  d7:
    d6:
    scale: 1e-40
  d8:
    d7:
    scale: 1e-40
objects:
  - d8:
