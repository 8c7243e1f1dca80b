// Hand-written SDL of examples/diffuse_back.yaml, for tests/test_looks_backside.py: the
// render of gencompile's SDL must match this one (PSNR >= 40 dB at 160x120).
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <0.05, 0.06, 0.1> }
camera { location <0, 1.6, -5> look_at <0, 0.9, 0> angle 50 }
light_source { <2, 6, 8> color rgb <1, 0.85, 0.6> }
light_source { <-6, 4, -6> color rgb <0.25, 0.3, 0.4> }
plane { y, 0 pigment { checker rgb 0.6, rgb <0.3, 0.3, 0.35> } }
#declare Paper = pigment { rgb <0.9, 0.9, 0.8> }
disc { <-1.6, 1, 0>, -z, 0.7 pigment { Paper } finish { diffuse 0.6 } }
disc { <0, 1, 0>, -z, 0.7 pigment { Paper } finish { diffuse 0.6, 0.3 } }
disc { <1.6, 1, 0>, -z, 0.7 pigment { Paper } finish { diffuse 0.6, 0.6 } }
