// functions.inc's internal functions 38 to 75 as isosurfaces: a quartic torus, a
// superellipsoid, a spiral, a woven mesh, bowed tubes, a pillow, a 2-D spike field and a
// swept lemniscate (negated where POV-Ray's sign puts the inside outside).
#version 3.7;
// The declarations functions.inc makes, here so that the scene needs no include path.
#declare f_lemniscate_of_gerono_2d = function { internal(39) }
#declare f_mesh1 = function { internal(40) }
#declare f_pillow = function { internal(48) }
#declare f_polytubes = function { internal(52) }
#declare f_spikes_2d = function { internal(63) }
#declare f_spiral = function { internal(64) }
#declare f_superellipsoid = function { internal(68) }
#declare f_torus2 = function { internal(71) }
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -9> look_at <0, 0, 0> angle 50 right x*image_width/image_height }
background { color rgb <0.2, 0.25, 0.35> }
light_source { <-5, 8, -9> color rgb 1 }
light_source { <6, 3, -7> color rgb 0.3 shadowless }
#declare Shiny = finish { phong 0.5 phong_size 40 };

isosurface { function { -f_torus2(x, y, z, 1, 0.6, 0.25) }
  contained_by { box { <-0.9, -0.3, -0.9>, <0.9, 0.3, 0.9> } } max_gradient 4.5
  rotate x*-50 translate <-3.1, 1, 0> pigment { color rgb <1, 0.6, 0.3> } finish { Shiny } }
isosurface { function { -f_superellipsoid(x, y, z, 0.3, 0.6) }
  contained_by { box { -1.05, 1.05 } } max_gradient 3
  scale 0.7 rotate <-25, 35, 0> translate <-1.05, 1, 0> pigment { color rgb <0.4, 0.8, 0.5> } finish { Shiny } }
isosurface { function { f_spiral(x, y, z, 0.3, 0.1, 0.95, 0, 0, 1) }
  contained_by { box { <-1, -0.15, -1>, <1, 0.15, 1> } } max_gradient 2
  rotate x*-55 translate <1.05, 1, 0> pigment { color rgb <0.6, 0.6, 1> } finish { Shiny } }
isosurface { function { f_mesh1(x, y, z, 0.3, 0.3, 1, 0.08, 1) - 0.06 }
  contained_by { box { <-0.85, -0.2, -0.85>, <0.85, 0.2, 0.85> } } max_gradient 2
  rotate x*-50 translate <3.1, 1, 0> pigment { color rgb <0.9, 0.9, 0.5> } finish { Shiny } }
isosurface { function { f_polytubes(x, y, z, 5, 0.5, 0, -0.35, 0, 0) - 0.12 }
  contained_by { box { <-0.8, -0.9, -0.8>, <0.8, 0.9, 0.8> } } max_gradient 2
  rotate x*-20 translate <-3.1, -1.1, 0> pigment { color rgb <0.9, 0.5, 0.8> } finish { Shiny } }
isosurface { function { f_pillow(x, y, z, 1) }
  contained_by { box { -1.05, 1.05 } } max_gradient 5
  scale 0.6 rotate <30, 40, 0> translate <-1.05, -1.1, 0> pigment { color rgb <0.5, 0.8, 0.9> } finish { Shiny } }
isosurface { function { f_spikes_2d(x, y, z, 0.5, 6, 6, 2) }
  contained_by { box { <-0.9, -0.35, -0.9>, <0.9, 0.6, 0.9> } } max_gradient 4
  rotate x*-30 translate <1.05, -1.2, 0> pigment { color rgb <1, 0.8, 0.3> } finish { Shiny } }
isosurface { function { -f_lemniscate_of_gerono_2d(x, y, z, 0.3, 1, 1, 1, 1, 0) }
  contained_by { box { <-2, -0.5, -2>, <2, 0.5, 2> } } max_gradient 5
  scale 0.45 rotate x*-40 translate <3.1, -1.1, 0> pigment { color rgb <0.7, 0.9, 0.4> } finish { Shiny } }
