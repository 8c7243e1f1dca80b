params: {s: 'chr(0)'}
objects: []
