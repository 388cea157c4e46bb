// A normal block edits the normal the object already has, or the #default one: an empty
// `normal { }`, a `slope_map`, or a `scale` all start from `onion .8 scale .4`.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -8> look_at 0 right x*image_width/image_height }
light_source { <200, 200, -100> color rgb 1 }
#default { pigment { rgb 1 } normal { onion .8 scale .4 } finish { phong 0.8 phong_size 200 } }
box { <-1, -1, 0>, <1, 1, 1> scale .85 translate <-2.5, 1.1, 0> }
box { <-1, -1, 0>, <1, 1, 1> scale .85 normal { } translate <0, 1.1, 0> }
box { <-1, -1, 0>, <1, 1, 1> scale .85 normal { slope_map { [0 <0, 1>] [1 <1, 1>] } } translate <2.5, 1.1, 0> }
box { <-1, -1, 0>, <1, 1, 1> scale .85 texture { normal { slope_map { [0 <0, 1>] [0.5 <1, 0>] [1 <0, -1>] } } } translate <-2.5, -1.1, 0> }
box { <-1, -1, 0>, <1, 1, 1> scale .85 texture { pigment { rgb <1, 0.5, 0.5> } } normal { scale 0.5 } translate <0, -1.1, 0> }
box { <-1, -1, 0>, <1, 1, 1> scale .85 normal { onion 0.4 } normal { scale 2 } translate <2.5, -1.1, 0> }
