objects:
  - let: {pi: 3}
    sphere: {radius: 1}
