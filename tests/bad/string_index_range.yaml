params: {s: '"abc"[3]'}
objects: []
