// The exact twin of scenes/bench/shell.json for POV-Ray 3.7: the course's
// hollow glass shell alone, no light, no board (scripts/povray-twins.sh,
// docs/accuracy.md). The conventions are those of seed-twin.pov.
#version 3.7;
#ifndef (DEPTH) #declare DEPTH = 8; #end

global_settings {
  max_trace_level DEPTH + 1
  adc_bailout 0
  ambient_light rgb 1
  assumed_gamma 1.0
}

camera {
  perspective
  location <0, 1.5, -6>
  look_at <0, 0.8, 0>
  right x * image_width / image_height
  angle 2 * degrees(atan(tan(radians(45 / 2)) * image_width / image_height))
}

background { rgb <0.2, 0.3, 0.8> }

difference {
  sphere { <1.2, 1, -0.5>, 1 }
  sphere { <1.2, 1, -0.5>, 0.9 }
  pigment { rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.02 / (1 - 0.9) phong 0.5 phong_size 100 reflection 0.1 }
  interior { ior 1.5 }
}
