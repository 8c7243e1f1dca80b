lights:
  - {color: White}
objects: []
