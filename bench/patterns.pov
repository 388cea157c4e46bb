// Pattern-heavy bench scene: 100 spheres with marble, wood and granite pigments and
// bumps normals, on a plane with a crackle pigment and a dents normal.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 9, -17> look_at <0, 0, 0> angle 55 right x*image_width/image_height }
light_source { <-20, 30, -25> color rgb 1 }
light_source { <15, 20, -10> color rgb 0.4 }
plane { y, -1 pigment { crackle color_map { [0 color rgb 0.2] [1 color rgb 0.7] } scale 0.8 } normal { dents 0.4 scale 0.5 } }
#declare Veins = color_map { [0 color rgb <0.9, 0.88, 0.85>] [0.6 color rgb <0.6, 0.55, 0.5>] [1 color rgb <0.2, 0.2, 0.25>] };
#declare Rings = color_map { [0 color rgb <0.85, 0.6, 0.35>] [0.7 color rgb <0.6, 0.35, 0.15>] [1 color rgb <0.4, 0.2, 0.1>] };
#declare Stone = color_map { [0 color rgb <0.3, 0.3, 0.35>] [0.5 color rgb <0.7, 0.65, 0.6>] [1 color rgb <0.9, 0.9, 0.85>] };
#declare I = 0;
#while (I < 100)
  #declare X = mod(I, 10) * 2.2 - 9.9;
  #declare Z = div(I, 10) * 2.2 - 9.9;
  #declare K = mod(I, 3);
  sphere { <X, 0, Z>, 1
    #if (K = 0) pigment { marble turbulence 0.8 color_map { Veins } scale 0.7 }
    #elseif (K = 1) pigment { wood turbulence 0.1 color_map { Rings } scale 0.2 rotate x*70 }
    #else pigment { granite color_map { Stone } scale 1.5 }
    #end
    normal { bumps 0.3 scale 0.15 }
    finish { phong 0.6 phong_size 40 }
  }
  #declare I = I + 1;
#end
