// A light projected through a shape that also stands in the scene: the light reaches
// the wall through the shape, and only the objects between the wall and the shape's near
// side shadow it, so the copy standing in the projector's place does not.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <2, 3, -10> look_at <-1, 2, 0> right x*image_width/image_height }
plane { y, 0 pigment { rgb 1 } }
plane { z, 0 pigment { rgb <0.3, 0.45, 0.7> } }
#declare Stencil = union {
  torus { 1.5, 0.15 rotate 90*x }
  box { <-1, -0.2, -0.1>, <1, 0.2, 0.1> }
  translate <-1, 3, -6>
}
object { Stencil pigment { rgb <0.6, 0.8, 0.2> } }
sphere { <-1.2, 2.8, -3>, 0.3 pigment { rgb <1, 0.3, 0.2> } }
light_source { <0, 4, -10> color rgb 2 projected_through { Stencil } }
light_source { <0, 3, -9> color rgb 0.8 shadowless }
