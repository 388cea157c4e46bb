// Interiors that fade light: seen through (fade_power 0 halves what is seen, at any
// depth) and in the shadows they cast (light through them fades by the length it
// travels inside, except with fade_power 0).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -100> right 60*4/3*x up 60*y look_at 0 }
light_source { <-60, 80, -120> color rgb 1 }
plane { -z, -15 pigment { checker color rgb <1, 1, 0> color rgb <0, 0.8, 0> scale 3 } finish { ambient 0.2 diffuse 0.8 } }
#macro Ball(P, Power)
  sphere { P, 8 pigment { rgbt <1, 1, 1, 0.9> } finish { ambient 0 diffuse 0 phong 1 phong_size 200 }
    interior { ior 1.05 fade_distance 12 fade_power Power } }
#end
Ball(<-15, 12, 0>, 0)
Ball(<15, 12, 0>, 1)
Ball(<-15, -12, 0>, 2)
Ball(<15, -12, 0>, 1000)
