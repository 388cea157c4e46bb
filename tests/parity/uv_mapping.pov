// uv_mapping on every shape that has surface coordinates: sphere, box, torus, lathe, sor,
// ovus, mesh (triangle uv_vectors), mesh2 (uv_vectors, uv_indices), bicubic_patch (corner
// uv_vectors) and parametric; as a texture, a pigment, a normal and a texture_map. The
// objects are moved, scaled and rotated: the coordinates follow the surface, and only the
// transforms written inside the texture move the pattern.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -9> look_at <0, 0.3, 0> angle 52 right x*image_width/image_height }
background { color rgb <0.25, 0.3, 0.4> }
light_source { <-6, 9, -7> color rgb 1 }
light_source { <5, 4, -8> color rgb 0.35 }
#declare Check = texture { uv_mapping
  pigment { checker color rgb <0.95, 0.9, 0.8> color rgb <0.8, 0.15, 0.1> scale <1/8, 1/4, 1> }
  finish { ambient 0.1 diffuse 0.8 phong 0.4 } }
#declare Bands = pigment { uv_mapping gradient x color_map { [0 color rgb <0.1, 0.3, 0.9>] [1 color rgb <0.9, 0.9, 0.2>] } }

plane { y, -1 texture { pigment { color rgb 0.7 } finish { ambient 0.1 diffuse 0.8 } } }
sphere { 0, 1 texture { Check } rotate <20, 40, 0> scale 0.9 translate <-3.2, 0, 1.2> }
box { <-0.8, -1, -0.8>, <0.8, 0.8, 0.8>
  texture { uv_mapping pigment { checker color rgb <0.2, 0.7, 0.3> color rgb 0.95 scale 0.05 } }
  rotate y*35 translate <-1, 0, 1.5> }
torus { 0.8, 0.3 texture { Check } rotate <-50, 20, 0> translate <1.1, 0, 1.4> }
lathe { cubic_spline 6, <0.2, -1.2>, <0.5, -1>, <0.9, -0.3>, <0.5, 0.4>, <0.8, 1>, <0.6, 1.3>
  pigment { Bands scale 0.25 } finish { phong 0.5 } translate <3.2, 0, 1.4> }
sor { 6, <0.2, -1.2>, <0.5, -1>, <0.8, -0.3>, <0.5, 0.4>, <0.7, 0.9>, <0.6, 1.3>
  texture { uv_mapping checker
    texture { pigment { color rgb <0.9, 0.5, 0.1> } finish { phong 0.8 } }
    texture { pigment { color rgb <0.1, 0.1, 0.3> } }
    scale <0.125, 0.2, 1> }
  scale 0.8 translate <-3, -0.05, -1.4> }
ovus { 0.7, 0.45 texture { Check } translate <-1.3, -0.3, -1.3> }
mesh {
  triangle { <-0.8, -1, 0>, <0.8, -1, 0>, <0.8, 0.6, 0> uv_vectors <0, 0>, <1, 0>, <1, 1> }
  triangle { <-0.8, -1, 0>, <0.8, 0.6, 0>, <-0.8, 0.6, 0> uv_vectors <0, 0>, <1, 1>, <0, 1> }
  texture { uv_mapping gradient x texture_map {
    [0.3 pigment { color rgb <0.9, 0.2, 0.6> } finish { phong 1 }]
    [0.7 pigment { color rgb <0.2, 0.8, 0.8> }] } }
  rotate y*-20 translate <0.2, 0, -1.2> }
mesh2 {
  vertex_vectors { 4, <-0.8, -1, 0>, <0.8, -1, 0>, <0.8, 0.6, 0>, <-0.8, 0.6, 0> }
  uv_vectors { 3, <0, 0>, <1, 0.25>, <0.5, 1> }
  face_indices { 2, <0, 1, 2>, <0, 2, 3> }
  uv_indices { 2, <0, 1, 2>, <0, 2, 1> }
  pigment { uv_mapping checker color rgb <0.95, 0.95, 0.3> color rgb <0.3, 0.2, 0.6> scale 0.2 }
  rotate y*25 translate <1.9, 0, -1.3> }
bicubic_patch { type 1 u_steps 4 v_steps 4 uv_vectors <0, 0>, <2, 0>, <2, 1>, <0, 1>
  <-0.8, -1, 0>, <-0.3, -1, 0.3>, <0.3, -1, -0.3>, <0.8, -1, 0>,
  <-0.8, -0.3, 0.2>, <-0.3, -0.3, 0.5>, <0.3, -0.3, 0.1>, <0.8, -0.3, 0>,
  <-0.8, 0.3, 0>, <-0.3, 0.3, 0.2>, <0.3, 0.3, 0.4>, <0.8, 0.3, 0.1>,
  <-0.8, 0.9, 0>, <-0.3, 0.9, 0>, <0.3, 0.9, 0.2>, <0.8, 0.9, 0>
  texture { Check } translate <3.6, 0, -1.2> }
parametric { function { u } function { v } function { 0.25 * sin(3 * u) }
  <-0.9, -0.9>, <0.9, 0.9> contained_by { box { <-1, -1, -0.5>, <1, 1, 0.5> } } precompute 10 x, y, z
  pigment { uv_mapping gradient y color_map { [0 color rgb <0.8, 0.1, 0.1>] [1 color rgb <0.1, 0.6, 0.9>] } scale 0.3 }
  normal { uv_mapping gradient x 0.5 scale 0.2 }
  rotate x*-20 scale 0.6 translate <0, 1.9, 3> }
