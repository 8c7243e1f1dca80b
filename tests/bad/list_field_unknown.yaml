params: {parts: [{r: 1}]}
objects:
  - repeat: {q: parts}
    sphere: {radius: q.radius}
