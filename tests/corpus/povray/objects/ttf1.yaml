# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# POV-Ray 3.7's scenes/objects/ttf1.pov (CC-BY-SA 3.0, by the POV-Ray Team), translated:
# two lines of text in crystal.ttf over a checkered disc. concat("Version:",
# str(version, 0, 1)) is written out as the string it makes, "Version:3.7".
settings: {assumed_gamma: 1.9}
camera:
  location: [0, 10, -20]
  angle: 60
  right: [1.3333333, 0, 0]
  look_at: [0, 0, 0]
environment: {background: [0.5, 0.5, 0.5]}
lights:
  - {location: [20, 30, -100], color: White}
materials:
  red_text:
    pigment: [1, 0.2, 0.2]
    finish: {ambient: 0.2, diffuse: 0.6, phong: 0.3, phong_size: 100}
objects:
  - text: {text: POV-Ray, font: crystal.ttf, depth: 2}
    translate: [-2, 0, -7]
    material: red_text
    scale: [4, 4, 1]
    rotate: [0, 10, 0]
  - text: {text: "Version:3.7", font: crystal.ttf, depth: 2}
    translate: [-2, 0, 8]
    material: red_text
    scale: [4, 4, 1]
    rotate: [0, -5, 0]
  - disc: {center: [0, -1, 0], normal: [0, 1, 0], radius: 5000}
    material:
      pigment: {pattern: checker, color_map: [[0, "[0.2, 1, 0.2]*0.5"], [1, [1, 1, 1]]], scale: 10}
      finish: {ambient: 0.2, diffuse: 0.6}
