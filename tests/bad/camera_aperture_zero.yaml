camera: {location: [0, 0, -5], focal_blur: {aperture: 0, focal_point: 0}}
objects: []
