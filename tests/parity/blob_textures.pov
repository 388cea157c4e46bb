// Blob component textures: a gradient on a squashed component, a checker with its own
// finish, a cylinder with a pigment alone, and a negative component showing the blob's
// texture, blended across the seams by the components' fields.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5> look_at <0, 0, 0> right x*image_width/image_height }
light_source { <-4, 6, -5> color rgb 1 }
background { color rgb <0.1, 0.1, 0.2> }
plane { y, -1.2 pigment { checker color rgb 1 color rgb 0.5 } }
blob { threshold 0.6
  sphere { <0, 0, 0>, 1.3, 1
    pigment { gradient x color_map { [0 color rgb <1, 0, 0>] [1 color rgb <1, 1, 0>] } }
    scale <1, 0.8, 1> translate -0.6*x }
  sphere { <0, 0, 0>, 1.3, 1
    texture { pigment { checker color rgb <0, 0, 1> color rgb <0, 1, 1> scale 0.3 } finish { phong 0.8 } }
    translate 0.7*x }
  cylinder { <-1, 0.8, 0>, <1, 0.8, 0.5>, 0.5, 1 pigment { color rgb <0, 1, 0> } }
  sphere { <0, -0.2, -0.8>, 0.6, -1.5 }
  pigment { color rgb 1 }
  rotate 20*y translate 0.1*y
}
