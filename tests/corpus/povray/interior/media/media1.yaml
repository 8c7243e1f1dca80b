# yaml-language-server: $schema=../../../../../schemas/scene.schema.json
# POV-Ray 3.7's scenes/interior/media/media1.pov (CC-BY 3.0, see the original beside
# this file), translated: a participating medium filling the scene, lit by spotlights.
settings: {assumed_gamma: 1.0}
params: {Intensity: 2}
camera: {location: [10, 6, -20], direction: [0, 0, 1.5], look_at: [0, 4, 0]}
environment:
  media: {scattering: {type: 1, color: 0.03}, intervals: 1, samples: 5, method: 3}
lights:
  - {location: [0, 15, 0], color: [0.7, 0.7, 0.7], media_interaction: false, shadowless: true}
  - location: [-10, 15, -5]
    color: "[1, .3, .3]*Intensity"
    spotlight: {point_at: [0, 5, 0], radius: 10, falloff: 15, tightness: 1}
    media_attenuation: true
  - location: [0, 15, -5]
    color: "[.3, 1, .3]*Intensity"
    spotlight: {point_at: [0, 5, 0], radius: 10, falloff: 15, tightness: 1}
    media_attenuation: true
  - location: [10, 15, -5]
    color: "[.3, .3, 1]*Intensity"
    spotlight: {point_at: [0, 5, 0], radius: 10, falloff: 15, tightness: 1}
    media_attenuation: true
objects:
  - box: {corner1: [-20, 0, -20], corner2: [20, 20, 20]}   # the room
    material: {pigment: [1, 1, 1], finish: {ambient: 0.2, diffuse: 0.5}}
    hollow: true
  - sphere: {center: [0, 5, 0], radius: 1}                   # the ball
    material: {pigment: [1, 1, 1], finish: {ambient: 0.3, diffuse: 0.7, phong: 1}}
