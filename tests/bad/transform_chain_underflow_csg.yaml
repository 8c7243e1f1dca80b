define:
  t:
    params: [n]
    if: n > 0
    then:
      union:
        - t: {n: n - 1}
        - sphere: {radius: 1}
      scale: [1, 1e-40, 1]
    else:
      sphere: {radius: 1}
objects:
  - t: {n: 9}
