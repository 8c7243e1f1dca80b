# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# POV-Ray 3.7's scenes/interior/atten1.pov (by Dieter Bayer; CC-BY 3.0, see the original
# beside this file), translated: distance based attenuation in translucent objects.
settings: {assumed_gamma: 1}
params: {IOR: 1.05, Distance: 20, Col1: -15, Col2: 35, Row1: 25, Row2: -5}
camera:
  type: orthographic
  location: [0, 0, -100]
  right: 80*4/3*x
  up: 80*y
  look_at: [0, 0, 0]
materials:
  translucent:
    pigment: [1, 1, 1, 0, 0.9]
    finish: {ambient: 0, diffuse: 0, phong: 1, phong_size: 200}
objects:
  - plane: {normal: -z, distance: -20}   # the checkered wall
    material:
      pigment: {pattern: checker, color_map: [[0, Yellow], [1, Green]], scale: 4}
      finish: {ambient: 0.2, diffuse: 0.8}
  - sphere: {center: [Col1, Row1, 0], radius: 10}   # translucent, without attenuation
    material: {base: translucent, interior: {ior: IOR, fade_distance: Distance, fade_power: 0}}
  - sphere: {center: [Col2, Row1, 0], radius: 10}   # translucent, with linear attenuation
    material: {base: translucent, interior: {ior: IOR, fade_distance: Distance, fade_power: 1}}
  - sphere: {center: [Col1, Row2, 0], radius: 10}   # translucent, with quadratic attenuation
    material: {base: translucent, interior: {ior: IOR, fade_distance: Distance, fade_power: 2}}
  - sphere: {center: [Col2, Row2, 0], radius: 10}   # translucent, with cubic attenuation
    material: {base: translucent, interior: {ior: IOR, fade_distance: Distance, fade_power: 3}}
lights:
  - {location: [10000, 10000, -10000], color: White}
