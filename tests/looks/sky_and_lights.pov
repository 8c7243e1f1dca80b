// Hand-written SDL of examples/sky_and_lights.yaml, for tests/test_looks.py.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera {
  location <0, 1.6, -9>
  right x*image_width/image_height
  angle 60
  look_at <0, 1.8, 0>
}
sky_sphere {
  pigment { gradient y color_map { [0 rgb <0.85, 0.9, 1>] [0.3 rgb <0.35, 0.55, 0.9>] [1 rgb <0.1, 0.2, 0.6>] } }
  pigment {
    bozo turbulence 0.4
    color_map { [0 rgbt <1, 1, 1, 0.1>] [0.5 rgbt <1, 1, 1, 1>] [1 rgbt <1, 1, 1, 1>] }
    scale <0.3, 0.06, 0.3>
  }
}
fog {
  fog_type 2 distance 6 color rgb <0.85, 0.88, 0.95> fog_offset 0 fog_alt 0.3
  turbulence <0.3, 0.1, 0.3> octaves 4 omega 0.5 lambda 2
}
rainbow {
  direction <0.1, -0.25, 1> angle 42.5 width 5 distance 1000 jitter 0.01
  color_map {
    [0.0 rgbf <1.0, 0.5, 1.0, 1.0>] [0.1 rgbf <1.0, 0.5, 1.0, 0.8>]
    [0.21 rgbf <0.5, 0.5, 1.0, 0.8>] [0.36 rgbf <0.2, 0.2, 1.0, 0.8>]
    [0.5 rgbf <0.2, 1.0, 0.2, 0.8>] [0.64 rgbf <1.0, 1.0, 0.2, 0.8>]
    [0.78 rgbf <1.0, 0.5, 0.2, 0.8>] [0.9 rgbf <1.0, 0.2, 0.2, 0.8>]
    [1.0 rgbf <1.0, 0.2, 0.2, 1.0>]
  }
}
light_source { <30, 40, -20> rgb <1, 0.95, 0.85> parallel point_at <0, 0, 0> }
light_source {
  <3, 4, -2> rgb <0.6, 1.2, 2.0>
  cylinder point_at <3, 0, 1> radius 0.7 falloff 0.9 tightness 0
}
light_source {
  <-3, 2.5, -1.5> rgb <1.5, 0.7, 0.3>
  spotlight point_at <-2.5, 0, 0> radius 25 falloff 40
  fade_distance 2 fade_power 2
  looks_like { sphere { 0, 0.12 pigment { rgb <1, 0.8, 0.5> } finish { ambient 1 diffuse 0 } } }
}
plane { y, 0 pigment { rgb <0.35, 0.5, 0.3> } finish { diffuse 0.7 } }
box { <-0.6, 0, -0.6>, <0.6, 2.4, 0.6> rotate 30*y
  pigment { rgb <0.8, 0.75, 0.7> } finish { phong 0.4 phong_size 30 } }
sphere { <-2.5, 0.5, 0>, 0.5 pigment { rgb 1 } }
cylinder { <3, 0, 1>, <3, 0.8, 1>, 0.5 pigment { rgb 1 } finish { specular 0.4 roughness 0.05 } }
