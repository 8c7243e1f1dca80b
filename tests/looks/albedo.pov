// Hand-written SDL of tests/test_albedo.py's scene: gencompile's SDL must render like it
// (PSNR >= 40 dB at 160x120).
#version 3.7;
global_settings { assumed_gamma 1.0 mm_per_unit 20 subsurface { samples 20, 10 } }
camera { location <0, 1, -4> look_at 0 }
light_source { <-5, 6, -5> rgb 1 }
plane { y, -1 pigment { rgb 0.6 } }
sphere { <-1.1, 0, 0>, 0.9
  pigment { rgb <0.9, 0.5, 0.3> }
  finish { diffuse albedo 0.7 brilliance 2 phong albedo 0.5 phong_size 30 }
}
sphere { <1.1, 0, 0>, 0.9
  pigment { rgb <0.9, 0.8, 0.6> }
  finish { diffuse 0.6 specular 0.3 roughness 0.02 subsurface { translucency <1, 0.6, 0.3> } }
  interior { ior 1.4 }
}
