params: {s: '"a" < 2'}
objects: []
