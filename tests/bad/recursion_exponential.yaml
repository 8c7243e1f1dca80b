define:
  t:
    params: [n]
    if: n < 20
    then:
      union:
        - t: {n: n + 1}
        - t: {n: n + 1}
        - t: {n: n + 1}
        - t: {n: n + 1}
        - t: {n: n + 1}
    else: {sphere: {radius: 1}}
objects:
  - t: {n: 0}
