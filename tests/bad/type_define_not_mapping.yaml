define:
  thing: 5
objects:
  - thing:
