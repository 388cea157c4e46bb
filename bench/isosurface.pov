// Isosurfaces filling the frame: a bumpy sphere, a torus written as a function, and a
// twisted rounded box, on a plane. Measures the function interpreter and the
// max_gradient-bounded root search.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.2, -4.2> look_at <0, 0.5, 0> angle 55 right x*image_width/image_height }
background { color rgb <0.25, 0.3, 0.4> }
light_source { <-6, 10, -8> color rgb 1 }
light_source { <6, 5, -6> color rgb 0.3 }
plane { y, -0.3 pigment { color rgb <0.55, 0.5, 0.45> } }
#declare F = finish { phong 0.5 specular 0.2 };
isosurface { function { sqrt(x*x + y*y + z*z) - 0.8 + 0.08 * sin(x * 14) * sin(y * 14) * sin(z * 14) }
  contained_by { box { -1, 1 } } max_gradient 2.3
  translate <-1.3, 0.8, 0.4> pigment { color rgb <1, 0.8, 0.2> } finish { F } }
isosurface { function { sqrt(pow(sqrt(x*x + z*z) - 0.7, 2) + y*y) - 0.25 }
  contained_by { box { <-1, -0.3, -1>, <1, 0.3, 1> } } max_gradient 1.1
  rotate x*-30 translate <1.2, 0.6, 0.3> pigment { color rgb <0.3, 0.6, 1> } finish { F } }
#declare Twist = function(x, y, z, a) { max(abs(x*cos(a) - z*sin(a)), abs(y), abs(x*sin(a) + z*cos(a))) - 0.45 };
isosurface { function { Twist(x, y, z, y * 2) }
  contained_by { box { -0.8, 0.8 } } max_gradient 2.5
  translate <0, 0.5, -1.0> pigment { color rgb <0.9, 0.4, 0.5> } finish { F } }
