# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# POV-Ray 3.7's scenes/lights/arealit1.pov (CC-BY 3.0, see the original beside this
# file), translated: how an area light's grid size affects soft shadows. finish.inc's
# Dull and Shiny are written by value.
settings: {assumed_gamma: 1}
params: {SpacingX: 20, Radius: 5, LightX: 15, LightY: 40, LightZ: -40, SRadius: 0, SFalloff: 11}
materials:
  SphereTexture: {pigment: Red, finish: {specular: 1, roughness: 0.001}}   # Shiny
objects:
  - plane: {normal: -z, distance: -20}   # a back wall to cast shadows onto
    material: {pigment: Black, finish: {specular: 0.5, roughness: 0.15}}   # Dull
  - sphere: {center: [-SpacingX, 0, 0], radius: Radius}
    material: SphereTexture
  - sphere: {center: [0, 0, 0], radius: Radius}
    material: SphereTexture
  - sphere: {center: [SpacingX, 0, 0], radius: Radius}
    material: SphereTexture
lights:
  - location: [0, LightY, LightZ]
    color: White
    area_light: {axis1: [8, 0, 0], axis2: [0, 8, 0], size1: 3, size2: 3, adaptive: 0, jitter: true}
    spotlight: {point_at: [-SpacingX, 0, 0], tightness: 0, radius: SRadius, falloff: SFalloff}
  - location: [0, LightY, LightZ]
    color: White
    area_light: {axis1: [8, 0, 0], axis2: [0, 8, 0], size1: 5, size2: 5, adaptive: 0, jitter: true}
    spotlight: {point_at: [0, 0, 0], tightness: 0, radius: SRadius, falloff: SFalloff}
  - location: [0, LightY, LightZ]
    color: White
    area_light: {axis1: [8, 0, 0], axis2: [0, 8, 0], size1: 17, size2: 17, adaptive: 0, jitter: true}
    spotlight: {point_at: [SpacingX, 0, 0], tightness: 0, radius: SRadius, falloff: SFalloff}
  - {location: [0, -15, -120], color: Gray10}
camera:
  location: [0, -15, -120]
  right: x*image_width/image_height
  angle: 35
  look_at: [0, -15, 0]
