params: {a: b}
objects: []
