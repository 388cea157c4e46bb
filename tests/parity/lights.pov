// Area lights (adaptive, jittered, circular, oriented, parallel, area_illumination),
// a spotlight with an area, and a light projected through an object.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -9> look_at <0, 0.5, 0.5> angle 50 right x*image_width/image_height }
background { color rgb 0.02 }
plane { y, 0 pigment { color rgb 0.8 } finish { ambient 0.02 diffuse 0.8 } }
sphere { <-2, 0.6, 0.5>, 0.6 pigment { color rgb 1 } finish { ambient 0.02 phong 0.5 } }
box { <1.5, 0, -0.5>, <2.5, 1, 0.5> pigment { color rgb 1 } finish { ambient 0.02 specular 0.5 } }
cylinder { <0, 0, 1.5>, <0, 1.2, 1.5>, 0.3 pigment { color rgb <1, 0.8, 0.6> } }

light_source { <-3, 6, -3> color rgb 0.4
  area_light <2, 0, 0>, <0, 0, 2>, 6, 6 adaptive 1 jitter circular orient }
light_source { <4, 6, -2> color rgb <0.25, 0.3, 0.35> parallel point_at <0, 0, 0>
  area_light <1, 0, 0>, <0, 0, 1>, 4, 4 adaptive 0 }
light_source { <1, 3, -3> color rgb <0.4, 0.3, 0.2> spotlight point_at <1, 0, 0> radius 25 falloff 40
  area_light <2, 0, 0>, <0, 0, 2>, 3, 3 adaptive 0 area_illumination }
light_source { <0, 6, 1> color rgb 0.3
  projected_through { box { <-1.5, 3, -1.5>, <1.5, 3.1, 2.5> } } }
