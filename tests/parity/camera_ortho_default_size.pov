// An orthographic camera with neither angle, right nor up: POV-Ray sizes its view as the
// perspective camera's at the look_at distance (here about 6.7 units tall), not 1 unit.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 3, -6> look_at 0 }
light_source { <0, 300, 100> color rgb 1.5 }
plane { y, -3 pigment { checker color rgb <0.1, 0.4, 0.9>, color rgb <0.1, 0.6, 0.9> scale 0.5 } }
sphere { <2, 0, 1>, 0.7 pigment { rgb <1, 0, 0> } }
sphere { <-2, 0, 1>, 0.7 pigment { rgb <0, 1, 0> } }
sphere { <0, 0, -2>, 0.7 pigment { rgb <0, 0, 1> } }
