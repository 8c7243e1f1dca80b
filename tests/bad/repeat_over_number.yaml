objects:
  - repeat: {i: '2 + 1'}
    sphere: {radius: i}
