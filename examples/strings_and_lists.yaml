# yaml-language-server: $schema=../schemas/scene.schema.json
# Strings, list comprehensions and list functions: a clock dial whose twelve numerals are
# made by str() in a generator, a star extruded from a comprehension of its points, and
# a ring of pebbles placed by seeded rands() (the same on every run).
params:
  radii: [0.9, 0.45]                              # the star's two radii, alternating
  star: "[[radii[i % len(radii)]*cos(a), radii[i % len(radii)]*sin(a)]
           for i in range(0, 15) let a = i*tau/16]"
  jitter: rands(-0.08, 0.08, 24, 7)               # one offset per pebble
camera: {location: [0, 5, -5.2], look_at: [0, 0, 0.2], angle: 50}
lights:
  - {location: [4, 9, -6], color: White}
  - {location: [-6, 4, -3], color: White*0.35, shadowless: true}
environment: {background: [0.1, 0.12, 0.16]}
objects:
  - cylinder: {base: [0, -0.1, 0], cap: [0, 0, 0], radius: 2.3}
    material: {pigment: [0.85, 0.82, 0.72]}
  - repeat: {h: {from: 1, to: 12}}                # numerals 1 ... 12, each its own text
    text: {text: {expr: str(h)}, font: timrom.ttf, size: 0.42, depth: 0.06,
           halign: center, valign: center}
    rotate: [90, 0, 0]
    translate: "[1.8*sin(h*tau/12), 0.06, 1.8*cos(h*tau/12)]"
    material: {pigment: [0.15, 0.15, 0.2]}
  - linear_extrude: {height: 0.12, profile: {polygon: {points: star}}}
    rotate: [-90, 0, 0]
    material: {pigment: [0.9, 0.55, 0.15], finish: {specular: 0.5, roughness: 0.03}}
  - repeat: {k: {from: 0, to: 23}}
    sphere: {center: "[(2.15 + jitter[k])*sin(k*tau/24), 0.05, (2.15 + jitter[k])*cos(k*tau/24)]",
             radius: 0.05}
    material: {pigment: "[0.3 + 3*jitter[k], 0.45, 0.6]"}
