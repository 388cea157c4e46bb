// A sphere of radius 0.001 around the eye, seen by every camera ray before anything else:
// its transmit of 4 and ambient 1 stretch the contrast of the whole image. Camera rays
// start on no surface, so they must meet it however close it is.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 1, 0> right x*image_width/image_height }
sphere { <0, 2, -6>, 0.001 hollow pigment { color rgb 0.5 transmit 4 } finish { ambient 1 diffuse 0 } }
light_source { <3, 8, -4> color rgb 1 }
plane { y, 0 pigment { gradient x triangle_wave color_map { [0 rgb 0.3] [1 rgb 0.9] } scale 0.5 } }
sphere { <0, 1, 0>, 1 pigment { gradient y triangle_wave color_map { [0 rgb 0.3] [1 rgb 0.9] } scale 0.2 } }
