// A camera normal, and ripples and waves as pigment and normal: their wave sources and
// frequencies are POV-Ray's own, and the camera's pattern is evaluated on the image.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera {
  location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*image_width/image_height
  normal { ripples 0.15 scale 0.3 }
}
light_source { <5, 8, -6> color rgb 1 }
sky_sphere { pigment { gradient y color_map { [0 rgb <0.9, 0.9, 1>] [1 rgb <0.2, 0.3, 0.8>] } } }
plane { y, 0 pigment { color rgb 0.8 } normal { waves 0.6 scale 0.5 } finish { specular 0.6 } }
sphere { <0, 1, 0>, 1
  pigment { ripples frequency 3 color_map { [0 rgb <1, 0.3, 0.2>] [1 rgb <1, 0.9, 0.3>] } }
  finish { phong 0.5 }
}
sphere { <2, 0.6, 1>, 0.6 pigment { waves scale 0.3 color_map { [0 rgb 0.1] [1 rgb <0.3, 1, 0.4>] } } }
