// bicubic_patch: a curved patch, a flat-stepped one and a CSG union of two, on a
// plane with shadows.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.8, 0> angle 50 right x*image_width/image_height }
background { color rgb <0.2, 0.25, 0.35> }
light_source { <-5, 9, -7> color rgb 1 }
light_source { <6, 4, -5> color rgb 0.3 }
plane { y, -0.5 pigment { checker color rgb 0.8 color rgb 0.5 } }
#declare Saddle = bicubic_patch { type 1 u_steps 3 v_steps 3
  <0, 0, 2>, <1, 0, 0>, <2, 0, 0>, <3, 0, -2>,
  <0, 1, 0>, <1, 1, 0>, <2, 1, 0>, <3, 1, 0>,
  <0, 2, 0>, <1, 2, 0>, <2, 2, 0>, <3, 2, 0>,
  <0, 3, 2>, <1, 3, 0>, <2, 3, 0>, <3, 3, -2>
}
object { Saddle pigment { checker color rgb <1, 0.2, 0.1> color rgb 1 rotate 90*x }
  finish { phong 0.8 } translate <-1.5, 0, 0> scale 0.7 rotate <20, -40, 0> translate <-2, 0.2, 0> }
// No steps: two flat triangles.
bicubic_patch { type 0
  <0, 0, 0>, <1, 0.5, 0>, <2, 0.5, 0>, <3, 0, 0>,
  <0, 0.5, 1>, <1, 1.5, 1>, <2, 1.5, 1>, <3, 0.5, 1>,
  <0, 0.5, 2>, <1, 1.5, 2>, <2, 1.5, 2>, <3, 0.5, 2>,
  <0, 0, 3>, <1, 0.5, 3>, <2, 0.5, 3>, <3, 0, 3>
  pigment { color rgb <0.3, 0.8, 0.4> } translate <-1.5, -0.4, -1.5> scale 0.5 translate <0.3, 0, -1.2> }
// A dome of two patches, finely stepped in one direction only.
#declare Half = bicubic_patch { type 1 u_steps 4 v_steps 2
  <-1, 0, 0>, <-1, 0, 0.55>, <-0.55, 0, 1>, <0, 0, 1>,
  <-1, 0.55, 0>, <-1, 0.55, 0.55>, <-0.55, 0.55, 1>, <0, 0.55, 1>,
  <-0.55, 1, 0>, <-0.55, 1, 0.3>, <-0.3, 1, 0.55>, <0, 1, 0.55>,
  <0, 1, 0>, <0, 1, 0>, <0, 1, 0>, <0, 1, 0>
}
union { object { Half } object { Half rotate 180*y }
  pigment { color rgb <0.9, 0.75, 0.3> } finish { phong 0.5 specular 0.3 }
  scale 1.2 translate <2, -0.5, 0.5> }
