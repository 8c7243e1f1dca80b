params: {p: {value: 1, min: 2, max: 1}}
objects: []
