// A quaternion julia_fractal with |c| > 1: POV-Ray caps the escape radius (and the
// bounding sphere) at 2, which cuts the set where orbits would return.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -5> look_at 0 angle 45 }
light_source { <-3, 4, -5>, rgb 1 }
light_source { <3, 1, -5>, rgb 0.3 shadowless }
background { rgb <0.1, 0.1, 0.2> }
julia_fractal { <-1.1, 0.25, 0.1, 0.0> quaternion sqr max_iteration 6 precision 30
  pigment { rgb <1, 0.8, 0.5> } finish { phong 0.5 } rotate <20, 30, 0> }
