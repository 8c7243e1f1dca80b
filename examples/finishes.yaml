# yaml-language-server: $schema=../schemas/scene.schema.json
# Finishes, transparency, interiors and media: POV-Ray 3.7's finish keywords on a row of
# spheres (a Phong highlight and its size, a specular one and its roughness, a metal
# with an amount, a Fresnel reflection block, iridescence, emission and ambient colours,
# conserve_energy), a glass sphere (filter, ior, dispersion, fade) and a hollow sphere
# filled with glowing media, under an area light.
settings: {assumed_gamma: 1.0, max_trace_level: 10}
camera: {location: [0, 3.2, -8], look_at: [0, 0.9, 0], angle: 48}
lights:
  - location: [-4, 8, -6]
    color: White
    area_light: {axis1: [1.5, 0, 0], axis2: [0, 0, 1.5], size1: 4, size2: 4, adaptive: 1, jitter: false}
  - {location: [6, 5, -8], color: White*0.3, shadowless: true}
environment: {background: [0.10, 0.12, 0.16]}
materials:
  plastic: {pigment: [0.85, 0.15, 0.1], finish: {phong: 0.9, phong_size: 60}}
objects:
  - plane: {normal: y, distance: 0}
    material:
      pigment: {pattern: checker, color_map: [[0, [0.75, 0.75, 0.75]], [1, [0.35, 0.35, 0.4]]], scale: 0.8}
      finish: {diffuse: 0.8, reflection: {min: 0, max: 0.3, fresnel: true}, conserve_energy: true}
  - sphere: {center: [-3, 0.6, 1.2], radius: 0.6}       # Phong highlight, phong_size 60
    material: plastic
  - sphere: {center: [-1.5, 0.6, 1.2], radius: 0.6}     # specular + roughness, ambient colour
    material: {pigment: [0.2, 0.5, 0.9], finish: {specular: 0.7, roughness: 0.02, ambient: [0.02, 0.02, 0.08]}}
  - sphere: {center: [0, 0.6, 1.2], radius: 0.6}        # a metal: metallic amount, reflection block
    material:
      pigment: [0.9, 0.7, 0.3]
      finish: {diffuse: 0.3, specular: 0.8, roughness: 0.005, metallic: 0.8, brilliance: 3,
               reflection: {min: [0.3, 0.25, 0.1], max: [0.7, 0.6, 0.3], falloff: 2, metallic: 1}}
  - sphere: {center: [1.5, 0.6, 1.2], radius: 0.6}      # iridescence and crand
    material:
      pigment: [0.3, 0.3, 0.3]
      finish: {irid: {amount: 0.35, thickness: 0.5, turbulence: 0.3}, crand: 0.05, phong: 0.5}
  - sphere: {center: [3, 0.6, 1.2], radius: 0.6}        # emission colour
    material: {pigment: [1, 0.85, 0.4], finish: {emission: [0.5, 0.35, 0.1], diffuse: 0.4}}
  - sphere: {center: [-2.2, 0.8, -1.2], radius: 0.8}      # glass: filter, ior, dispersion, fade
    material:
      pigment: [0.9, 1, 0.95, 0.9]
      finish: {specular: 0.9, roughness: 0.001, reflection: {min: 0.02, max: 1, fresnel: true}, conserve_energy: true}
      interior: {ior: 1.5, dispersion: 1.02, dispersion_samples: 7, fade_distance: 1.5, fade_power: 2,
                 fade_color: [0.2, 0.8, 0.5]}
  - sphere: {center: [2.0, 0.8, -1.2], radius: 0.8}       # a hollow sphere of glowing media
    hollow: true
    material:
      pigment: {color: White, transmit: 1}
      interior:
        media:
          emission: [2.5, 1.0, 0.2]
          absorption: [0.1, 0.3, 0.6]
          method: 3
          intervals: 1
          samples: [5, 5]
          density: {pattern: onion, color_map: [[0, White], [0.6, [0.3, 0.3, 0.3]], [1, Black]], scale: 0.8}
