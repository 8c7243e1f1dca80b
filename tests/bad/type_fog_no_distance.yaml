environment: {fog: {color: White}}
objects: []
