// Square pavements: nine polyomino tilings on panels with the corner shapes (form, interior,
// exterior) varied, a grout map, a pavement normal and a pavement texture_map.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 9, -7.5> look_at <0, 0, 0.3> angle 50 right x*image_width/image_height }
background { color rgb 0.1 }
light_source { <-5, 12, -6> color rgb 1 }
light_source { <6, 8, -4> color rgb 0.35 shadowless }

#declare Grout = color_map { [0 rgb <0.85, 0.75, 0.55>] [0.6 rgb <0.85, 0.75, 0.55>] [0.8 rgb <0.55, 0.3, 0.2>] [1 rgb 0.1] };
#macro Panel(X, Z, T, P, F, I, E, S)
  box { <-1.6, -0.1, -1.05>, <1.6, 0, 1.05>
    pigment { pavement number_of_sides 4 number_of_tiles T pattern P form F interior I exterior E
      color_map { Grout } scale S rotate y * 7 }
    finish { ambient 0.15 diffuse 0.8 }
    translate <X, 0, Z> }
#end

Panel(-3.5,  2.4, 2, 1, 0, 0, 0, 0.3)
Panel( 0.0,  2.4, 3, 2, 1, 1, 1, 0.3)
Panel( 3.5,  2.4, 4, 3, 2, 2, 2, 0.3)
Panel(-3.5,  0.0, 4, 5, 3, 1, 0, 0.3)
Panel( 0.0,  0.0, 5, 4, 0, 2, 1, 0.25)
Panel( 3.5,  0.0, 5, 12, 2, 0, 2, 0.25)
Panel(-3.5, -2.4, 6, 9, 1, 2, 0, 0.25)
Panel( 0.0, -2.4, 6, 21, 3, 2, 2, 0.25)
Panel( 3.5, -2.4, 6, 35, 2, 1, 1, 0.25)

sphere { <0, 0.8, 4.4>, 0.8
  texture { pavement number_of_sides 4 number_of_tiles 4 pattern 2 form 2 scale 0.25 rotate x * 90
    texture_map {
      [0 pigment { color rgb <0.3, 0.5, 0.9> } finish { phong 0.6 }]
      [0.7 pigment { color rgb <0.3, 0.5, 0.9> } finish { phong 0.6 }]
      [0.9 pigment { color rgb 0.9 }] } } }
plane { y, -0.1
  pigment { color rgb 0.6 }
  normal { pavement number_of_sides 4 number_of_tiles 3 pattern 1 exterior 2 bump_size 0.5 scale 0.5 }
}
