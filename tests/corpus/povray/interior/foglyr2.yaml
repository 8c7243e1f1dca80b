# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# POV-Ray 3.7's scenes/interior/foglyr2.pov (by Dieter Bayer; CC-BY 3.0, see the original
# beside this file), translated: two layers of ground fog with turbulence.
settings: {assumed_gamma: 1}
camera:
  location: [0, 20, -100]
  angle: 65
  up: [0, 1, 0]
  right: x*image_width/image_height
environment:
  background: SkyBlue
  fog:
    - {color: Blue, type: ground, alt: 0.35, offset: 0, distance: 1.5,
       turbulence: [.15, .15, .15], omega: 0.35, lambda: 1.25, octaves: 5}
    - {color: Orange, type: ground, alt: 1.45, offset: 0, distance: 1.5,
       turbulence: [.2, .2, .2], omega: 0.40, lambda: 1.25, octaves: 5}
lights:
  - {location: [100, 120, 40], color: White}
materials:
  shiny: {finish: {ambient: 0.2, diffuse: 0.6, phong: 1.0, phong_size: 20}}
objects:
  - plane: {normal: y, distance: -10}   # the checkered floor
    material:
      pigment: {pattern: checker, color_map: [[0, Yellow], [1, Green]], scale: 20}
      finish: {ambient: 0.2, diffuse: 0.8}
  - sphere: {center: [0, 25, 0], radius: 40}
    material: {base: shiny, pigment: Red}
  - sphere: {center: [-100, 150, 200], radius: 20}
    material: {base: shiny, pigment: Green}
  - sphere: {center: [100, 25, 100], radius: 30}
    material: {base: shiny, pigment: Blue}
