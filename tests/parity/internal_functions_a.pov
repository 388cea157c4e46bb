// Isosurfaces of functions.inc's internal functions 0 to 37: algebraic surfaces held to
// -10..10 (negated where their inside is positive), distance-like shapes and Gaussian blobs.
#version 3.7;
// The functions as functions.inc declares them, so the scene needs no include file.
#declare f_bicorn = function { internal(4) }
#declare f_bifolia = function { internal(5) }
#declare f_blob2 = function { internal(7) }
#declare f_comma = function { internal(9) }
#declare f_cross_ellipsoids = function { internal(10) }
#declare f_glob = function { internal(22) }
#declare f_heart = function { internal(23) }
#declare f_helix1 = function { internal(25) }
#declare f_hyperbolic_torus = function { internal(31) }
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.5, -15> look_at <0, 0, 0> angle 50 right x*image_width/image_height }
background { color rgb <0.2, 0.25, 0.35> }
light_source { <-5, 9, -9> color rgb 1 }
light_source { <6, 4, -6> color rgb 0.35 shadowless }
#declare Shiny = finish { phong 0.5 phong_size 40 };

// Top row: the bicorn, the heart, the comma.
isosurface { function { -f_bicorn(x, y, z, 0.5, 1) } contained_by { box { -1.2, 1.2 } } max_gradient 12
  pigment { color rgb <1, 0.6, 0.3> } finish { Shiny } rotate <-25, 30, 0> translate <-3.2, 2.3, 0> }
isosurface { function { -f_heart(x, y, z, 0.25) } contained_by { box { <-0.8, -1.1, -1.2>, <0.8, 1.1, 1.1> } } max_gradient 12
  pigment { color rgb <0.9, 0.3, 0.4> } finish { Shiny } rotate <-90, 0, 0> translate <0, 2.3, 0> }
isosurface { function { f_comma(x, y, z, 1.6) } contained_by { box { -1.3, 1.3 } } max_gradient 1.5
  pigment { color rgb <0.4, 0.8, 0.5> } finish { Shiny } rotate <-40, 0, 0> translate <3.2, 2.3, 0> }

// Middle row: a double helix, two Gaussian blobs, the hyperbolic torus.
isosurface { function { f_helix1(x, y, z, 2, 1.5, 0.15, 0.6, 1, 1, 0) } contained_by { box { <-0.9, -1.2, -0.9>, <0.9, 1.2, 0.9> } }
  max_gradient 3 pigment { color rgb <0.6, 0.6, 1> } finish { Shiny } rotate <0, 0, 20> translate <-3.2, 0, 0> }
isosurface { function { f_blob2(x, y, z, 1, 2.5, 1, 0.4) } contained_by { box { <-1.0, -1, -1>, <2, 1, 1> } } max_gradient 2
  pigment { color rgb <1, 0.85, 0.3> } finish { Shiny } translate <-0.5, 0, 0> }
isosurface { function { -f_hyperbolic_torus(x, y, z, 0.4, 0.6, 0.35) } contained_by { box { -1.1, 1.1 } } max_gradient 6
  pigment { color rgb <0.3, 0.8, 0.9> } finish { Shiny } rotate <30, 30, 0> translate <3.2, 0, 0> }

// Bottom row: the bifolium revolved, crossed ellipsoids, the glob.
isosurface { function { -f_bifolia(x, y, z, 0.5, 3) } contained_by { box { -1.2, 1.2 } } max_gradient 12
  pigment { color rgb <0.8, 0.5, 1> } finish { Shiny } rotate <-20, 0, 0> translate <-3.2, -2.6, 0> }
isosurface { function { f_cross_ellipsoids(x, y, z, 0.12, 3, 1, 0.45) } contained_by { box { -1.2, 1.2 } } max_gradient 3
  pigment { color rgb <0.9, 0.9, 0.9> } finish { Shiny } rotate <30, 40, 0> translate <0, -2.3, 0> }
isosurface { function { -f_glob(x, y, z, 1) } contained_by { box { <-1.05, -0.3, -0.3>, <0.05, 0.3, 0.3> } } max_gradient 2
  pigment { color rgb <0.5, 0.9, 0.4> } finish { Shiny } scale 2.2 rotate <0, 30, 20> translate <4.3, -2.3, 0> }
