// bicubic_patch with flatness: patches cut coarser where they are flat enough, the
// flatness measured where each patch is placed (scaled inside the patch, or by an
// object and a union around it), type 0 and type 1, and a patch pinched at one edge.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -9> look_at <0, 0.6, 0> angle 50 right x*image_width/image_height }
background { color rgb <0.2, 0.25, 0.35> }
light_source { <-5, 9, -7> color rgb 1 }
light_source { <6, 4, -5> color rgb 0.3 }
plane { y, -1 pigment { checker color rgb 0.8 color rgb 0.5 } }
// The saddle of POV-Ray's bezier.pov sample: flatness 0.1, 8 steps, scaled up.
bicubic_patch { type 1 flatness 0.1 u_steps 8 v_steps 8
  <0, 0, 2>, <1, 0, 0>, <2, 0, 0>, <3, 0, -2>,
  <0, 1, 0>, <1, 1, 0>, <2, 1, 0>, <3, 1, 0>,
  <0, 2, 0>, <1, 2, 0>, <2, 2, 0>, <3, 2, 0>,
  <0, 3, 2>, <1, 3, 0>, <2, 3, 0>, <3, 3, -2>
  pigment { checker color rgb <1, 0.2, 0.1> color rgb 1 rotate 90*x }
  finish { phong 0.8 }
  translate <-1.5, -1.5, 0> scale 0.9 rotate <30, -60, 0> translate <-2.2, 1, 0> }
// A wavy patch, declared at one size and placed at another, coarse (type 0).
#declare Wave = bicubic_patch { type 0 flatness 0.5 u_steps 4 v_steps 3
  <0, 0, 0.3>, <1, 0, -1>, <2, 0, 1.5>, <3, 0, 0>,
  <0, 1, 1>, <1, 1, 2>, <2, 1, -1>, <3, 1, 0.5>,
  <0, 2, -0.5>, <1, 2, 0.5>, <2, 2, 2>, <3, 2, -1>,
  <0, 3, 0>, <1, 3, 1.5>, <2, 3, -1.5>, <3, 3, 0.7>
}
object { Wave pigment { color rgb <0.3, 0.8, 0.4> } finish { phong 0.6 }
  translate <-1.5, -1.5, 0> rotate <60, 0, 0> scale 0.6 translate <0.3, 0.4, -2> }
// A cone pinched at its first row, in a scaled union with a mirrored copy.
#declare Cone = bicubic_patch { type 1 flatness 0.05 u_steps 4 v_steps 4
  <0, 1.5, 0>, <0, 1.5, 0>, <0, 1.5, 0>, <0, 1.5, 0>,
  <-1, 0.8, 0>, <-1, 0.8, 1>, <1, 0.8, 1>, <1, 0.8, 0>,
  <-1, 0.3, 0>, <-1, 0.3, 1.3>, <1, 0.3, 1.3>, <1, 0.3, 0>,
  <-1, 0, 0>, <-1, 0, 1.4>, <1, 0, 1.4>, <1, 0, 0>
}
union { object { Cone } object { Cone scale <1, 1, -1> }
  pigment { color rgb <0.9, 0.75, 0.3> } finish { phong 0.5 specular 0.3 }
  scale 1.3 rotate 20*y translate <2.3, -1, 0.5> }
