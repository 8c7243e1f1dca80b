params: {s: '"a" + 1'}
objects: []
