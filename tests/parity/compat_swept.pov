// Swept shapes and text: lathe (all spline kinds), sor, prism (all spline kinds, both
// sweeps, a sub-polygon hole) and text with kerning.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.8, 0.3> angle 55 right x*image_width/image_height }
background { color rgb <0.25, 0.3, 0.4> }
light_source { <-6, 10, -8> color rgb 1 }
light_source { <6, 5, -6> color rgb 0.3 }
plane { y, 0 pigment { color rgb <0.55, 0.5, 0.45> } }
#declare F = finish { phong 0.5 specular 0.2 };

lathe { cubic_spline 6, <0.1, -0.1>, <0.4, 0>, <0.5, 0.5>, <0.2, 1>, <0.35, 1.3>, <0.3, 1.5>
  translate <-2.8, 0, 0.6> pigment { color rgb <0.95, 0.95, 1> } finish { F } }
lathe { quadratic_spline 6, <0, 0>, <0.5, 0>, <0.3, 0.6>, <0.5, 1.0>, <0.1, 1.4>, <0, 1.5>
  translate <-1.6, 0, 1.2> pigment { color rgb <0.3, 0.8, 0.5> } finish { F } }
lathe { bezier_spline 8, <0, 0>, <0.8, 0>, <0.6, 0.8>, <0.3, 1>, <0.3, 1>, <0.1, 1.2>, <0.4, 1.5>, <0, 1.6>
  sturm translate <-2.2, 0, -1.2> pigment { color rgb <0.4, 0.5, 1> } finish { F } }
sor { 5, <0, 0>, <0.4, 0>, <0.3, 0.6>, <0.45, 1.1>, <0.35, 1.3> open
  translate <-0.5, 0, 1.6> pigment { color rgb <0.8, 0.6, 0.3> } finish { F } }
sor { 6, <0.2, -0.2>, <0.5, 0>, <0.2, 0.5>, <0.6, 0.9>, <0.3, 1.4>, <0.1, 1.6>
  translate <-0.9, 0, -0.4> pigment { color rgb <0.3, 0.7, 0.9> } finish { F } }
prism { linear_sweep linear_spline 0, 0.6, 7, <0.5, 0>, <0.25, 0.43>, <-0.25, 0.43>, <-0.5, 0>, <-0.25, -0.43>, <0.25, -0.43>, <0.5, 0>
  translate <0.5, 0, -1.5> pigment { color rgb <0.3, 0.8, 0.8> } finish { F } }
prism { 0, 0.8, 10, <-0.6, -0.6>, <0.6, -0.6>, <0.6, 0.6>, <-0.6, 0.6>, <-0.6, -0.6>, <-0.3, -0.3>, <0.3, -0.3>, <0.3, 0.3>, <-0.3, 0.3>, <-0.3, -0.3>
  rotate y*30 translate <0.9, 0, 1.4> pigment { color rgb <0.9, 0.5, 0.3> } finish { F } }
prism { cubic_spline 0, 0.5, 8, <0.5, -0.5>, <0.5, 0.5>, <-0.5, 0.5>, <-0.5, -0.5>, <0.5, -0.5>, <0.5, 0.5>, <-0.5, 0.5>, <-0.5, -0.5>
  translate <2.2, 0, -0.4> pigment { color rgb <0.5, 0.9, 0.4> } finish { F } }
prism { conic_sweep quadratic_spline 0.3, 1, 7, <0.4, -0.4>, <0.4, 0.4>, <-0.4, 0.4>, <-0.4, -0.4>, <0.4, -0.4>, <0.4, 0.4>, <0.2, 0.7>
  rotate x*180 translate <2.6, 1.0, 1.5> pigment { color rgb <0.9, 0.3, 0.6> } finish { F } }
prism { bezier_spline 0, 0.3, 8, <0, 0>, <0.5, 0>, <0.5, 0.5>, <0, 0.5>, <0, 0.5>, <-0.5, 0.5>, <-0.5, 0>, <0, 0>
  translate <1.2, 0, -2.2> pigment { color rgb <0.4, 0.4, 1> } finish { F } }
text { ttf "DejaVuSans.ttf" "AVWay" 0.2, 0 scale 0.8 translate <-1.6, 2.2, 2.2> pigment { color rgb <0.9, 0.2, 0.2> } finish { F } }
text { ttf "timrom.ttf" "Tower 42" 0.3, <0.03, 0> scale 0.6 rotate y*-15 translate <0.2, 1.5, 0.4> pigment { color rgb <0.9, 0.8, 0.2> } finish { F } }
