// light_group: objects lit by their group's lights (and the enclosing groups'), the
// scene's other lights only with global_lights on; shadows from every object; light
// groups inside a difference.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -9> look_at <0, 0.8, 0> angle 50 right x*image_width/image_height }
light_source { <-10, 10, -10> color rgb 0.8 }
plane { y, 0 pigment { color rgb 0.7 } }
// Lit by its own red light only; a box outside the group stands between that light and it.
light_group {
  light_source { <8, 3, -2> color rgb <1, 0.2, 0.2> }
  sphere { <-2, 1, 0>, 1 pigment { color rgb 1 } }
  global_lights off
}
box { <1.5, 0.2, -1.2>, <1.7, 2.5, 0.2> pigment { color rgb <0.3, 0.8, 0.3> } }
// Its own blue light and the global one.
light_group {
  light_source { <0, 8, -6> color rgb <0.2, 0.3, 1> }
  sphere { <2.5, 1, 1>, 1 pigment { color rgb 1 } finish { phong 0.6 } }
  global_lights on
}
// Nested: the inner sphere sees the outer group's green light as well as its own.
#declare Inner = light_group {
  light_source { <-3, 6, -8> color rgb <1, 1, 0.3> }
  sphere { <0, 0.6, -2>, 0.6 pigment { color rgb 1 } }
}
light_group {
  light_source { <0, 2, -10> color rgb <0.2, 0.9, 0.2> }
  Inner
  cylinder { <0, 0, 2>, <0, 2.5, 2>, 0.4 pigment { color rgb 1 } }
  translate x*0.2
}
// With CSG: the part cut away shows the second group's light.
difference {
  light_group { sphere { <-4.2, 2.8, 2>, 0.8 pigment { rgb 1 } } light_source { <-100, 0, -100> rgb <1, 0, 0> } global_lights off }
  light_group { sphere { <-4.2, 3.3, 2>, 0.6 pigment { rgb 1 } } light_source { <100, 100, 0> rgb <0, 0, 1> } global_lights off }
  rotate <-20, 0, 0>
}
