define:
  t:
    params: [n]
    if: n > 0
    then: {intersection: [{difference: [{intersection: [{difference: [{union: [{intersection: [{t: {n: n - 1}}]}]}, {sphere: {radius: 1}}]}]}, {box: {corner1: -2, corner2: 2}}]}]}
    else: {sphere: {radius: 1}}
objects:
  - t: {n: 63}
