// mesh2 faces with three texture indices blend a texture per corner by the hit's
// barycentric weights, as in POV-Ray; the faces with one index show one texture.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -4> look_at 0 angle 50 right x*image_width/image_height }
light_source { <-3, 5, -6> color rgb 1 }
background { color rgb <0.1, 0.1, 0.15> }
mesh2 {
  vertex_vectors { 6, <-2, -1, 0>, <0, -1, 0>, <-1, 1, 0>, <0, 1, 0>, <2, 1, 0>, <1, -1, 0.5> }
  texture_list { 3,
    texture { pigment { color rgb <1, 0.1, 0.1> } finish { ambient 0.1 diffuse 0.8 } }
    texture { pigment { color rgb <0.1, 1, 0.1> } finish { ambient 0.1 diffuse 0.8 } }
    texture { pigment { checker color rgb <0.2, 0.3, 1> color rgb 1 scale 0.25 } finish { ambient 0.1 diffuse 0.8 phong 0.6 } }
  }
  face_indices { 4,
    <0, 1, 2>, 0, 1, 2,
    <1, 3, 2>, 2, 1, 0,
    <1, 5, 3>, 1,
    <5, 4, 3>, 0, 0, 2
  }
  rotate <10, -20, 0>
}
