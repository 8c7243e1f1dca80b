camera: {location: [0, 0, -5], look_at: [0, 0, 0]}
lights:
  - {location: [9, 9, -9]}
objects:
  - sphere: {radius: 1}
    hollow: true
    material: {interior: {media: {scattering: {type: 2, color: 0.5, eccentricity: 0.3}}}}
