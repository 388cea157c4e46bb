// The omnimax projection: boxes and spheres around the camera, a checkered floor.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { omnimax location <0, 1.5, 0> look_at <0, 2, 5> right x*image_width/image_height }
light_source { <-5, 10, -3> color rgb 1 }
background { color rgb <0.5, 0.6, 0.8> }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.3 } }
sphere { <0, 1.5, 5>, 1 pigment { color rgb <1, 0.3, 0.2> } finish { phong 0.5 } }
box { <-4, 0, 1>, <-3, 3, 2> pigment { color rgb <0.2, 0.8, 0.3> } }
box { <3, 0, 1>, <4, 4, 2> pigment { color rgb <0.2, 0.3, 0.9> } }
sphere { <0, 5, 1>, 0.7 pigment { color rgb <1, 0.9, 0.2> } }
cylinder { <-1.5, 0, -2>, <1.5, 0.5, -2>, 0.3 pigment { color rgb 1 } }
