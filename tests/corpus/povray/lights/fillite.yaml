# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# POV-Ray 3.7's scenes/lights/fillite.pov (by Dan Farmer; CC-BY 3.0, see the original
# beside this file), translated: shadowless lighting. finish.inc's Shiny is written by
# value (specular 1, roughness 0.001).
settings: {assumed_gamma: 1.0}
environment: {background: Blue}
camera:
  location: [0, 3, -5]
  angle: 55
  right: x*image_width/image_height
  look_at: 0
lights:
  - {location: [20, 40, -30], color: White, shadowless: true}
  - {location: [-5, 2, -3], color: White*0.2, shadowless: true}
objects:
  - union:
      - box: {corner1: [-1, -1, -1], corner2: [1, 1, 1]}
      - sphere: {center: [0, 1, 0], radius: 1}
    rotate: -y*45
    material:
      pigment: Scarlet
      finish: {specular: 1, roughness: 0.001, ambient: 0, diffuse: 0.8}   # Shiny, then its changes
  - plane: {normal: y, distance: -1}
    material:
      pigment: {pattern: checker, color_map: [[0, Yellow], [1, Blue]], scale: 0.3}
      finish: {ambient: 0, diffuse: 1}
