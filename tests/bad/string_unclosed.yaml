params: {s: '"abc'}
objects: []
