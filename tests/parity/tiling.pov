// The tiling pattern: twelve of the 27 tilings on panels, with grout maps that step at each
// kind's edge value, a tiling normal, a tiling texture_map and the three Penrose tilings.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 9, -7.5> look_at <0, 0, 0.3> angle 52 right x*image_width/image_height }
background { color rgb 0.1 }
light_source { <-5, 12, -6> color rgb 1 }
light_source { <6, 8, -4> color rgb 0.35 shadowless }

// Maps for K kinds: kind i flat in its own colour, darkening to grout near (i+1)/K.
#declare Grout1 = color_map {
  [0/1 rgb <0.35, 0.75, 0.9>] [(0+0.55)/1 rgb <0.35, 0.75, 0.9>] [(0+0.999)/1 rgb 0.15]
}
#declare Grout2 = color_map {
  [0/2 rgb <0.35, 0.75, 0.9>] [(0+0.55)/2 rgb <0.35, 0.75, 0.9>] [(0+0.999)/2 rgb 0.15]
  [1/2 rgb <0.95, 0.45, 0.55>] [(1+0.55)/2 rgb <0.95, 0.45, 0.55>] [(1+0.999)/2 rgb 0.15]
}
#declare Grout3 = color_map {
  [0/3 rgb <0.35, 0.75, 0.9>] [(0+0.55)/3 rgb <0.35, 0.75, 0.9>] [(0+0.999)/3 rgb 0.15]
  [1/3 rgb <0.95, 0.45, 0.55>] [(1+0.55)/3 rgb <0.95, 0.45, 0.55>] [(1+0.999)/3 rgb 0.15]
  [2/3 rgb <0.35, 0.6, 0.3>] [(2+0.55)/3 rgb <0.35, 0.6, 0.3>] [(2+0.999)/3 rgb 0.15]
}
#declare Grout6 = color_map {
  [0/6 rgb <0.35, 0.75, 0.9>] [(0+0.55)/6 rgb <0.35, 0.75, 0.9>] [(0+0.999)/6 rgb 0.15]
  [1/6 rgb <0.95, 0.45, 0.55>] [(1+0.55)/6 rgb <0.95, 0.45, 0.55>] [(1+0.999)/6 rgb 0.15]
  [2/6 rgb <0.35, 0.6, 0.3>] [(2+0.55)/6 rgb <0.35, 0.6, 0.3>] [(2+0.999)/6 rgb 0.15]
  [3/6 rgb <0.95, 0.85, 0.4>] [(3+0.55)/6 rgb <0.95, 0.85, 0.4>] [(3+0.999)/6 rgb 0.15]
  [4/6 rgb <0.5, 0.4, 0.8>] [(4+0.55)/6 rgb <0.5, 0.4, 0.8>] [(4+0.999)/6 rgb 0.15]
  [5/6 rgb <0.9, 0.6, 0.2>] [(5+0.55)/6 rgb <0.9, 0.6, 0.2>] [(5+0.999)/6 rgb 0.15]
}

#macro Panel(X, Z, N, K, S)
  box { <-1.25, -0.1, -0.95>, <1.25, 0, 0.95>
    pigment { tiling N color_map { K } scale S }
    finish { ambient 0.15 diffuse 0.8 }
    translate <X, 0, Z> }
#end

Panel(-4.2,  2.3,  2, Grout1, 0.3)
Panel(-1.4,  2.3,  5, Grout3, 0.3)
Panel( 1.4,  2.3,  7, Grout2, 0.25)
Panel( 4.2,  2.3,  9, Grout3, 0.3)
Panel(-4.2,  0.0, 13, Grout3, 0.35)
Panel(-1.4,  0.0, 16, Grout3, 0.2)
Panel( 1.4,  0.0, 19, Grout3, 0.25)
Panel( 4.2,  0.0, 21, Grout6, 0.3)
Panel(-4.2, -2.3, 22, Grout3, 0.15)
Panel(-1.4, -2.3, 25, Grout6, 0.35)
Panel( 1.4, -2.3, 26, Grout2, 0.35)
Panel( 4.2, -2.3, 27, Grout2, 0.35)

// A bevelled normal and a texture_map on a ball.
sphere { <0, 0.8, 4.2>, 0.8
  texture { tiling 24 scale 0.2 rotate x * 90
    texture_map {
      [0 pigment { color rgb <0.9, 0.6, 0.2> } finish { phong 0.6 }]
      [0.79 pigment { color rgb <0.9, 0.6, 0.2> } finish { phong 0.6 }]
      [0.8 pigment { color rgb <0.2, 0.3, 0.8> }]
      [1 pigment { color rgb 0.1 }] } } }
plane { y, -0.1
  pigment { color rgb 0.6 }
  normal { tiling 18 0.6 scale 0.4 }
}
