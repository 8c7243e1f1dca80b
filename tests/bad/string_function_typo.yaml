params: {s: 'strln("abc")'}
objects: []
