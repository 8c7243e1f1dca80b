define:
  t:
    params: [n]
    if: n > 0
    then:
      t: {n: n - 1}
      scale: 1e40
    else:
      sphere: {radius: 1}
objects:
  - t: {n: 9}
