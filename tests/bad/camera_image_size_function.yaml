camera: {location: [0, 0, -5], right: x*rand(image_width)}
objects: []
