# yaml-language-server: $schema=../schemas/scene.schema.json
# Text: a string in one of POV-Ray's TrueType fonts, extruded. SDL writes POV-Ray's own
# text object; the mesh targets sample the glyph outlines (fontTools) into a solid. A
# title centred on a plinth, a row of letters from a generator, each its own tilt.
camera: {location: [0, 2.2, -6], look_at: [0, 0.9, 0], angle: 48}
lights:
  - {location: [4, 8, -8], color: White}
  - {location: [-6, 3, -4], color: White*0.35, shadowless: true}
environment: {background: [0.1, 0.12, 0.16]}
objects:
  - plane: {normal: y, distance: 0}
    material: {pigment: [0.55, 0.55, 0.6]}
  - box: {corner1: [-2.6, 0, -0.3], corner2: [2.6, 0.5, 0.6]}
    material: {pigment: [0.3, 0.32, 0.4]}
  - text: {text: "gencompile", font: timrom.ttf, size: 1.1, depth: 0.25, halign: center}
    translate: [0, 0.5, 0]
    material: {pigment: [0.95, 0.6, 0.15], finish: {specular: 0.5, roughness: 0.03}}
  - repeat: {k: {from: 0, to: 5}}
    text: {text: "POVRay", font: cyrvetic.ttf, size: 0.6, depth: 0.1, spacing: 1.2,
           halign: center, valign: center}
    rotate: [0, -30 + 12*k, 0]
    translate: [0, 2.1 + 0.05*k, 1.5 + 0.5*k]
    material: {pigment: "[0.2 + 0.15*k, 0.5, 1 - 0.15*k]"}
