// Hand-written SDL of examples/scene_defaults.yaml, for tests/test_scene_defaults.py: the
// render of gencompile's SDL must match this one (PSNR >= 40 dB at 160x120).
#version 3.7;
#include "colors.inc"
#include "golds.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -7> look_at <0, 0.6, 0> angle 45 }
light_source { <-5, 8, -6> White }
light_source { <6, 4, -5> White*0.3 shadowless }

// declared before the #default: POV-Ray's default finish but for these two
#declare Box_Finish = finish { specular 0.6 roughness 0.01 }

#default {
  pigment { checker rgb <0.9, 0.85, 0.7>, rgb <0.3, 0.35, 0.5> scale 0.5 }
  finish { ambient 0.05 diffuse 0.8 phong 0.9 phong_size 80 }
  normal { bumps 0.25 scale 0.15 }
}
plane { y, 0 }
sphere { <-1.6, 0.7, 0>, 0.7 pigment { rgb <0.8, 0.2, 0.15> } }
box { <-0.55, 0, -0.55>, <0.55, 1.1, 0.55> finish { Box_Finish } rotate 30*y }
sphere { <1.6, 0.7, 0>, 0.7 texture { T_Gold_3C } }
