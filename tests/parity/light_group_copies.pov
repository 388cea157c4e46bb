// Copies of a declared light group, each lit by its own copy of the group's light (a
// declared light placed with light_source { Lamp }), and a light group inside a union.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -9> look_at <0, 0.8, 0> angle 50 right x*image_width/image_height }
light_source { <-10, 10, -10> color rgb 0.8 }
plane { y, 0 pigment { color rgb 0.7 } }
#declare Lamp = light_source { <8, 3, -2> color rgb <1, 0.2, 0.2> }
#declare G = light_group { light_source { Lamp } sphere { <0, 1, 0>, 1 pigment { color rgb 1 } } global_lights on }
object { G translate -2*x }
object { G translate 2*x scale 0.8 }
union { light_group { sphere { <0, 2.5, 2>, 0.5 pigment { rgb 1 } } light_source { <0, 10, -3> rgb <0.2, 1, 0.2> } } no_shadow }
