# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# POV-Ray 3.7's scenes/objects/prism3b.pov (with its prism3.inc), translated.
# This work is licensed under the Creative Commons Attribution 3.0 Unported License.
# To view a copy of this license, visit http://creativecommons.org/licenses/by/3.0/
# or send a letter to Creative Commons, 444 Castro Street, Suite 900, Mountain View,
# California, 94041, USA.
# Persistence Of Vision raytracer version 3.5 sample file.
# `right x*image_width/image_height` is written for the 4:3 images the scene is made for.
settings: {assumed_gamma: 1.0}
camera:                                 # prism3.inc
  location: [-10, 10, -10]
  right: [1.3333333333, 0, 0]
  up: z
  look_at: [0, 0, 0]
  angle: 20
lights:
  - {location: [0, 50, 10], color: [0.7, 0.7, 0.7]}
  - {location: [-30, 20, -50], color: [0.7, 0.7, 0.7]}
  - {location: [30, 20, -20], color: [0.7, 0.7, 0.7]}
objects:
  - plane: {normal: y, distance: -1}
    material: [0.1, 0.1, 0.1]
  - prism:
      spline: quadratic
      height1: 0.0
      height2: 1.0
      points: [[-0.228311, 0.228311],    # Outer prism
               [-1.000000, -1.000000],
               [1.000000, -1.000000],
               [0.228311, 0.228311],
               [-0.228311, 0.228311],
               [-1.000000, -1.000000],
               [-0.228311, 0.000000],    # 1st inner prism
               [-0.228311, -0.456621],
               [0.228311, -0.456621],
               [0.228311, 0.000000],
               [-0.228311, 0.000000],
               [-0.228311, -0.456621],
               [-0.479452, -0.273973],    # 2nd inner prism
               [-0.479452, -0.730594],
               [-0.022831, -0.730594],
               [-0.022831, -0.273973],
               [-0.479452, -0.273973],
               [-0.479452, -0.730594],
               [0.027397, -0.273973],    # 3rd inner prism
               [0.027397, -0.730594],
               [0.484018, -0.730594],
               [0.484018, -0.273973],
               [0.027397, -0.273973],
               [0.027397, -0.730594],
               [-0.228311, -0.502283],    # 4th inner prism
               [-0.228311, -0.958904],
               [0.228311, -0.958904],
               [0.228311, -0.502283],
               [-0.228311, -0.502283],
               [-0.228311, -0.958904]]
    material: {pigment: [1, 0.0, 0.0]}
    scale: [2, 0.2, 2]
    translate: 0.614*z
