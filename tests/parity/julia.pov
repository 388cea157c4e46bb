// julia_fractal: a quaternion sqr, a quaternion cube and a hypercomplex one, with few
// iterations so their surfaces are smooth enough to compare pixel for pixel.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -7> look_at <0, 0, 0> angle 50 right x*image_width/image_height }
background { color rgb <0.2, 0.25, 0.35> }
light_source { <-5, 9, -7> color rgb 1 }
light_source { <6, 4, -5> color rgb 0.3 shadowless }
julia_fractal { <-0.083, 0.0, -0.83, -0.025> quaternion sqr max_iteration 5 precision 20
  pigment { color rgb <1, 0.6, 0.3> } finish { phong 0.5 } rotate 30*y translate -2.2*x }
julia_fractal { <-0.2, 0.4, 0.1, 0.0> quaternion cube max_iteration 5 precision 20
  pigment { color rgb <0.4, 0.8, 0.5> } finish { phong 0.5 } rotate <20, 40, 0> }
julia_fractal { <-0.083, 0.0, -0.83, -0.025> hypercomplex sqr max_iteration 6 precision 30
  pigment { color rgb <0.6, 0.6, 1> } finish { phong 0.5 } rotate 30*y translate 2.2*x }
