// The mesh, mesh2 and height_field of the compat meshes scene (shared/compat/scenes/meshes.pov).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4.5, -9.5> look_at <0, 0.9, 0> angle 52 right x*image_width/image_height }
background { color rgb <0.25, 0.3, 0.4> }
light_source { <-6, 10, -8> color rgb 1 }
light_source { <6, 5, -6> color rgb 0.3 }
plane { y, 0 pigment { color rgb <0.55, 0.5, 0.45> } }
#declare F = finish { phong 0.5 specular 0.2 };

// A pyramid as a mesh; one face has its own texture.
#declare T_Red = texture { pigment { color rgb <1, 0.3, 0.2> } finish { F } };
mesh {
  triangle { <-0.8, 0, -0.8>, <0.8, 0, -0.8>, <0, 1.4, 0> texture { T_Red } }
  triangle { <0.8, 0, -0.8>, <0.8, 0, 0.8>, <0, 1.4, 0> }
  triangle { <0.8, 0, 0.8>, <-0.8, 0, 0.8>, <0, 1.4, 0> }
  triangle { <-0.8, 0, 0.8>, <-0.8, 0, -0.8>, <0, 1.4, 0> }
  pigment { color rgb <0.9, 0.8, 0.4> } finish { F }
  rotate y*20 translate <-3.2, 0, 1.2>
}
// An octahedron as a mesh2 with per-vertex normals and a texture list.
mesh2 {
  vertex_vectors { 6, <1,0,0>, <-1,0,0>, <0,1,0>, <0,-1,0>, <0,0,1>, <0,0,-1> }
  normal_vectors { 6, <1,0,0>, <-1,0,0>, <0,1,0>, <0,-1,0>, <0,0,1>, <0,0,-1> }
  texture_list { 2, texture { pigment { color rgb <0.3, 0.6, 1> } } texture { pigment { color rgb <0.9, 0.9, 0.9> } } }
  face_indices { 8,
    <0,2,4>, 0, <2,1,4>, 1, <1,3,4>, 0, <3,0,4>, 1,
    <2,0,5>, 1, <1,2,5>, 0, <3,1,5>, 1, <0,3,5>, 0 }
  finish { F }
  scale 0.7 rotate y*30 translate <-1.2, 0.7, 1.8>
}
height_field { function 64, 64 { 0.5 + 0.5 * sin(x * 12) * cos(y * 9) }
  smooth translate <-0.5, 0, -0.5> scale <2, 0.4, 1.5> translate <1.5, 0, 2.2>
  pigment { color rgb <0.4, 0.8, 0.4> } finish { F } }
