# yaml-language-server: $schema=../../../../../schemas/scene.schema.json
# POV-Ray 3.7's scenes/interior/media/hollow1.pov (by Dieter Bayer; CC-BY 3.0, see the
# original beside this file), translated: a solid and a hollow sphere in fog; only the
# hollow one is filled with it.
settings: {assumed_gamma: 1.0}
camera: {location: [0, 20, -100]}
environment:
  fog: {color: Gray50, distance: 80}
materials:
  checkered:
    pigment: {pattern: checker, color_map: [[0, Yellow], [1, Green]], scale: 20}
    finish: {ambient: 0.2, diffuse: 0.8}
  glass:
    pigment: [1, 1, 1, 0, 0.8]
    finish: {ambient: 0.0, diffuse: 0.0, phong: 1.0, phong_size: 200}
    interior: {ior: 1.05}
objects:
  - plane: {normal: y, distance: -10}   # the floor
    material: checkered
    hollow: true
  - plane: {normal: z, distance: 50}    # the wall
    material: checkered
    hollow: true
  - sphere: {center: [-26, 20, 0], radius: 25}   # solid (hollow no)
    material: glass
  - sphere: {center: [26, 20, 0], radius: 25}    # hollow: filled with fog
    material: glass
    hollow: true
lights:
  - {location: [500, 600, -200], color: 40000*White, media_attenuation: true}
