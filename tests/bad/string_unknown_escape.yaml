params: {s: '"a\q"'}
objects: []
