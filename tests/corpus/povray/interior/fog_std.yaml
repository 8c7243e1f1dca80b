# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# POV-Ray 3.7's scenes/interior/fog_std.pov (CC-BY 3.0, see the original
# beside this file), translated: fog without filter and transmittance.
settings: {assumed_gamma: 1}
camera:
  location: [0, 20, -100]
  direction: [0, 0, 1]
  up: [0, 1, 0]
  right: x*image_width/image_height
environment:
  background: SkyBlue
  fog: {color: [0.3, 0.5, 0.2, 0.0, 0.0], distance: 150}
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
