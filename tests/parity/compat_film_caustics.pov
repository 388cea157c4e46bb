// Iridescent films (irid in a finish, with irid_wavelength) and faked caustics in the
// shadows of transparent spheres.
#version 3.7;
global_settings { assumed_gamma 1.0 irid_wavelength rgb <0.68, 0.53, 0.47> }
camera { location <0, 3, -7> look_at <0, 0.8, 0> angle 50 right x*image_width/image_height }
background { color rgb <0.3, 0.35, 0.45> }
light_source { <2, 9, 5> color rgb 1 }
light_source { <-6, 4, -6> color rgb <0.3, 0.3, 0.35> }
plane { y, 0 pigment { checker color rgb 0.9, color rgb 0.6 scale 1.5 } finish { ambient 0.1 diffuse 0.8 } }
sphere { <-1.8, 1, 0>, 1 pigment { rgb <0.9, 0.85, 0.8> }
  finish { ambient 0.05 diffuse 0.6 phong 0.6 irid { 0.35 thickness 0.4 } } }
sphere { <0.4, 1.1, -0.6>, 1 pigment { rgbf <0.95, 1, 0.95, 0.9> } finish { ambient 0 diffuse 0.1 phong 0.8 }
  interior { ior 1.5 caustics 0.7 } }
sphere { <2.4, 0.7, 0.8>, 0.7 pigment { rgbt <0.6, 0.8, 1, 0.6> } finish { ambient 0.05 diffuse 0.3 }
  interior { ior 1.33 caustics 2 } }
box { <-0.6, 0, -0.6>, <0.6, 0.8, 0.6> rotate y*30 translate <-0.5, 0, 2.2> pigment { rgb 0.8 }
  finish { diffuse 0.5 specular 0.4 irid { 0.6 thickness 0.9 } } }
