// A glass box standing on a plane, turned 45 degrees: its bottom face and the plane
// coincide, and must not fight.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
camera { location <0, 2.2, -4> look_at <0, 0.4, 0> angle 45 right x*image_width/image_height }
background { color rgb <0.6, 0.7, 0.9> }
light_source { <-3, 6, -4> color rgb 1 }
plane { y, 0 pigment { checker color rgb 0.9, color rgb 0.2 scale 0.5 } }
box { <-0.6, 0, -0.6>, <0.6, 1.0, 0.6>
  rotate y*45
  pigment { color rgbf <0.95, 1, 0.95, 0.9> }
  finish { ambient 0 diffuse 0.1 phong 0.8 reflection 0.05 }
  interior { ior 1.5 } }
sphere { <1.4, 0.4, 0.8>, 0.4 pigment { color rgb <0.9, 0.3, 0.2> } }
