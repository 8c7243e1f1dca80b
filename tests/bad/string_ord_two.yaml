params: {s: 'ord("ab")'}
objects: []
