params: {p: {value: 1, maximum: 2}}
objects: []
