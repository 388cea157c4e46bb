// Bench: 100 x 100 = 10,000 differences of a box and a sphere, in a grid on a plane.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <-10, 30, -25> look_at <50, 0, 40> angle 60 right x*image_width/image_height }
background { color rgb <0.5, 0.6, 0.8> }
light_source { <-40, 100, -60> color rgb 1 }
plane { y, 0 pigment { color rgb 0.6 } }
#declare Cut = finish { ambient 0.1 diffuse 0.7 phong 0.4 };
#for (I, 0, 99)
  #for (J, 0, 99)
    difference {
      box { <-0.4, 0, -0.4>, <0.4, 0.8, 0.4> }
      sphere { <0.2, 0.8, -0.2>, 0.45 }
      pigment { color rgb <I/99, 0.5, J/99> }
      finish { Cut }
      translate <I, 0, J>
    }
  #end
#end
