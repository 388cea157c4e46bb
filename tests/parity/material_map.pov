// material_map: textures picked by an image's palette index, or by its red value when it
// has no palette, wrapping round the list; planar as written, spherical, and once.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.5, 0> angle 50 right x*image_width/image_height }
background { color rgb <0.3, 0.35, 0.45> }
light_source { <-5, 8, -6> color rgb 1 }
#declare T0 = texture { pigment { color rgb <0.9, 0.9, 0.85> } finish { phong 0.6 } }
#declare T1 = texture { pigment { color rgb <0.8, 0.2, 0.1> } }
#declare T2 = texture { pigment { checker color rgb <0.1, 0.5, 0.2> color rgb 1 scale 0.1 } }
#declare T3 = texture { pigment { color rgb <0.1, 0.2, 0.8> } finish { reflection 0.3 } }
plane { y, 0 texture { material_map { png "../fixtures/images/material_index.png"
  texture { T0 } texture { T1 } texture { T2 } texture { T3 } } rotate x*90 scale 3 translate <-3, 0, -1> } }
box { <-1, 0, -1>, <1, 2, 1>
  texture { material_map { png "../fixtures/images/material_red.png" texture { T1 } texture { T2 } texture { T3 } }
    translate <-0.5, -0.5, 0> scale 1.8 translate y } rotate y*30 translate <-1.6, 0, 0.5> }
sphere { <1.6, 1, 0>, 1
  texture { material_map { png "../fixtures/images/material_index.png" map_type 1
    texture { T3 } texture { T0 } texture { T1 } } } }
box { <0.2, 0, -2.6>, <2.8, 0.5, -1.6>
  texture { material_map { png "../fixtures/images/material_index.png" once texture { T1 } texture { T2 } }
    scale 1.2 translate <0.5, 0, 0> } }
