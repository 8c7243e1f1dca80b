# yaml-language-server: $schema=../schemas/scene.schema.json
# OpenSCAD's data files and tessellation: a plate extruded from a layer of a DXF drawing
# (data/bracket.dxf: a polyline with rounded corners, two circles and an ellipse), its
# width read from the drawing's dimension; a knob turned from another layer; a surface()
# of a colour PNG (data/terrain.png); and per-object segments: the same rotate_extrude
# of a circle at 6, 12 and 48 segments (mesh2 in SDL: a part of a turn). The OpenSCAD shapes are z up, turned upright here.
params:
  width: {dxf_dim: {file: data/bracket.dxf, name: width}}
camera: {location: [0, 10, -15], look_at: [0, 0.3, -0.8], angle: 50}
lights:
  - {location: [8, 14, -10], color: White}
  - {location: [-10, 6, -4], color: White*0.35, shadowless: true}
environment: {background: [0.12, 0.14, 0.18]}
objects:
  - plane: {normal: y, distance: 0}
    material: {pigment: {pattern: checker, color_map: [[0, [0.8, 0.8, 0.8]], [1, [0.5, 0.5, 0.55]]]}}
  - linear_extrude:                     # the plate, its curves at 48 segments a circle
      height: 0.5
      profile: {dxf: {file: data/bracket.dxf, layer: plate}}
    segments: 48
    rotate: [-90, 0, 0]
    translate: [-width/2 - 0.5, 0, 1.5]
    material: {pigment: [0.85, 0.3, 0.2], finish: {specular: 0.4, roughness: 0.05}}
  - rotate_extrude:                     # a knob: OpenSCAD's $fa = 6, $fs = 0.1
      profile: {dxf: {file: data/bracket.dxf, layer: knob}}
    fa: 6
    fs: 0.1
    rotate: [-90, 0, 0]
    translate: [3, 0, 0.5]
    material: {pigment: [0.95, 0.75, 0.2], finish: {specular: 0.5, roughness: 0.03}}
  - surface: {file: data/terrain.png, center: true}
    scale: [0.15, 0.15, 0.02]
    rotate: [-90, 0, 0]
    translate: [0, 0.02, -1.5]
    material: {pigment: [0.3, 0.6, 0.9], finish: {specular: 0.3}}
  - repeat: {k: [0, 1, 2]}
    rotate_extrude: {angle: 300, profile: {circle: {radius: 0.35}, translate: [0.8, 0.35, 0]}}
    segments: "[6, 12, 48][k]"
    rotate: [-90, 0, 0]
    translate: [-4 + 2.4*k, 0, -5.5]
    material: {pigment: [0.6, 0.85, 0.4], finish: {specular: 0.5, roughness: 0.03}}
