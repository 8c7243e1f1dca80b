camera: {type: fisheye, cylinder_type: 2, location: [0, 0, -5]}
objects: []
