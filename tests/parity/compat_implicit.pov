// Implicit surfaces: blobs (sphere and cylinder components, a negative component,
// transformed components) and isosurfaces in a box and in a sphere.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.2, -7> look_at <0, 0.6, 0> angle 50 right x*image_width/image_height }
background { color rgb <0.2, 0.25, 0.35> }
light_source { <-5, 9, -7> color rgb 1 }
light_source { <6, 4, -6> color rgb 0.35 }
plane { y, 0 pigment { color rgb <0.6, 0.55, 0.5> } }
#declare Shiny = finish { phong 0.6 phong_size 60 };

blob { threshold 0.6
  sphere { <-0.35, 0, 0>, 0.6, 1 }
  sphere { <0.35, 0.1, 0>, 0.55, 1 }
  cylinder { <0, -0.3, 0>, <0, 0.5, 0.3>, 0.25, 0.8 }
  translate <-2.2, 0.7, 0.5> pigment { color rgb <0.9, 0.5, 0.8> } finish { Shiny } }
// A squashed sphere with a bite taken out by a negative component, and a rotated
// cylinder component.
blob { threshold 0.5
  sphere { <0, 0, 0>, 0.8, 2 scale <1, 0.6, 1> }
  sphere { <0.45, 0.1, -0.3>, 0.45, -1.5 }
  cylinder { <-0.6, 0, 0>, <0.6, 0, 0>, 0.3, strength 1.2 rotate y*40 translate <0, 0.45, 0> }
  sturm
  translate <0, 0.5, -0.6> pigment { color rgb <0.4, 0.8, 0.5> } finish { Shiny } }
isosurface { function { sqrt(x*x + y*y + z*z) - 0.55 + 0.08 * sin(x * 14) * sin(y * 14) }
  contained_by { box { -0.7, 0.7 } } max_gradient 1.8
  translate <2.1, 0.7, 0.3> pigment { color rgb <1, 0.8, 0.2> } finish { Shiny } }
// A wavy sheet cut by its spherical container, closed by the container's wall.
isosurface { function { y - 0.2 * sin(x * 4) * cos(z * 3) }
  contained_by { sphere { 0, 0.7 } } threshold 0.1
  translate <0.3, 0.9, 1.8> pigment { color rgb <0.3, 0.6, 1> } finish { Shiny } }
