define:
  l0: {sphere: {radius: 0.1}}
  l1:
    union:
      - l0:
        translate: [0, 0, 0]
      - l0:
        translate: [1, 0, 0]
      - l0:
        translate: [2, 0, 0]
      - l0:
        translate: [3, 0, 0]
      - l0:
        translate: [4, 0, 0]
      - l0:
        translate: [5, 0, 0]
      - l0:
        translate: [6, 0, 0]
      - l0:
        translate: [7, 0, 0]
      - l0:
        translate: [8, 0, 0]
      - l0:
        translate: [9, 0, 0]
  l2:
    union:
      - l1:
        translate: [0, 0, 0]
      - l1:
        translate: [1, 0, 0]
      - l1:
        translate: [2, 0, 0]
      - l1:
        translate: [3, 0, 0]
      - l1:
        translate: [4, 0, 0]
      - l1:
        translate: [5, 0, 0]
      - l1:
        translate: [6, 0, 0]
      - l1:
        translate: [7, 0, 0]
      - l1:
        translate: [8, 0, 0]
      - l1:
        translate: [9, 0, 0]
  l3:
    union:
      - l2:
        translate: [0, 0, 0]
      - l2:
        translate: [1, 0, 0]
      - l2:
        translate: [2, 0, 0]
      - l2:
        translate: [3, 0, 0]
      - l2:
        translate: [4, 0, 0]
      - l2:
        translate: [5, 0, 0]
      - l2:
        translate: [6, 0, 0]
      - l2:
        translate: [7, 0, 0]
      - l2:
        translate: [8, 0, 0]
      - l2:
        translate: [9, 0, 0]
  l4:
    union:
      - l3:
        translate: [0, 0, 0]
      - l3:
        translate: [1, 0, 0]
      - l3:
        translate: [2, 0, 0]
      - l3:
        translate: [3, 0, 0]
      - l3:
        translate: [4, 0, 0]
      - l3:
        translate: [5, 0, 0]
      - l3:
        translate: [6, 0, 0]
      - l3:
        translate: [7, 0, 0]
      - l3:
        translate: [8, 0, 0]
      - l3:
        translate: [9, 0, 0]
  l5:
    union:
      - l4:
        translate: [0, 0, 0]
      - l4:
        translate: [1, 0, 0]
      - l4:
        translate: [2, 0, 0]
      - l4:
        translate: [3, 0, 0]
      - l4:
        translate: [4, 0, 0]
      - l4:
        translate: [5, 0, 0]
      - l4:
        translate: [6, 0, 0]
      - l4:
        translate: [7, 0, 0]
      - l4:
        translate: [8, 0, 0]
      - l4:
        translate: [9, 0, 0]
  l6:
    union:
      - l5:
        translate: [0, 0, 0]
      - l5:
        translate: [1, 0, 0]
      - l5:
        translate: [2, 0, 0]
      - l5:
        translate: [3, 0, 0]
      - l5:
        translate: [4, 0, 0]
      - l5:
        translate: [5, 0, 0]
      - l5:
        translate: [6, 0, 0]
      - l5:
        translate: [7, 0, 0]
      - l5:
        translate: [8, 0, 0]
      - l5:
        translate: [9, 0, 0]
  l7:
    union:
      - l6:
        translate: [0, 0, 0]
      - l6:
        translate: [1, 0, 0]
      - l6:
        translate: [2, 0, 0]
      - l6:
        translate: [3, 0, 0]
      - l6:
        translate: [4, 0, 0]
      - l6:
        translate: [5, 0, 0]
      - l6:
        translate: [6, 0, 0]
      - l6:
        translate: [7, 0, 0]
      - l6:
        translate: [8, 0, 0]
      - l6:
        translate: [9, 0, 0]
  l8:
    union:
      - l7:
        translate: [0, 0, 0]
      - l7:
        translate: [1, 0, 0]
      - l7:
        translate: [2, 0, 0]
      - l7:
        translate: [3, 0, 0]
      - l7:
        translate: [4, 0, 0]
      - l7:
        translate: [5, 0, 0]
      - l7:
        translate: [6, 0, 0]
      - l7:
        translate: [7, 0, 0]
      - l7:
        translate: [8, 0, 0]
      - l7:
        translate: [9, 0, 0]
  l9:
    union:
      - l8:
        translate: [0, 0, 0]
      - l8:
        translate: [1, 0, 0]
      - l8:
        translate: [2, 0, 0]
      - l8:
        translate: [3, 0, 0]
      - l8:
        translate: [4, 0, 0]
      - l8:
        translate: [5, 0, 0]
      - l8:
        translate: [6, 0, 0]
      - l8:
        translate: [7, 0, 0]
      - l8:
        translate: [8, 0, 0]
      - l8:
        translate: [9, 0, 0]
objects:
  - l9:
