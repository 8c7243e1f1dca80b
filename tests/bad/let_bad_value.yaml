objects:
  - let: {r: 1 +}
    sphere: {radius: r}
