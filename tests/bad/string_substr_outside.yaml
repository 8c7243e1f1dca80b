params: {s: 'substr("hello", 4, 3)'}
objects: []
