// A rotated box whose texture_map switches at its +x face (the gradient reaches 1 there)
// and an unrotated one whose faces lie on checker boundaries. Hit points must land on the
// faces as POV-Ray's do, or the faces speckle between the map's two ends.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.5, -7> look_at <0, 0.7, 0> angle 48 right x*image_width/image_height }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <4, 3, -6> color rgb 0.3 }
box { <-0.7, 0, -0.7>, <0.7, 1.4, 0.7>
  texture { gradient x texture_map {
    [0.2 pigment { color rgb <0.9, 0.15, 0.1> } finish { phong 1 }]
    [0.8 pigment { color rgb <0.2, 0.7, 0.2> } finish { diffuse 0.9 }] }
    scale 1.4 translate x*-0.7 }
  rotate y*30
}
box { <1.2, 0, -1.3>, <2.5, 1, 0.7> pigment { checker color rgb <0.9, 0.9, 0.2> color rgb <0.1, 0.2, 0.8> } }
plane { y, 0 pigment { color rgb 0.6 } }
