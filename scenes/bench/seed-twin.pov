// The exact twin of scenes/seed.json for POV-Ray 3.7: what whitted's CPU
// reference computes, pixel for pixel (scripts/povray-twins.sh,
// docs/accuracy.md). Unlike seed.pov (a timing twin, with POV-Ray's own
// defaults), every difference of convention is undone here:
// * POV-Ray is left-handed, whitted right-handed: x is negated.
// * `angle` is horizontal: 2 atan(tan(vfov / 2) * W / H).
// * max_trace_level counts the primary ray: whitted's depth + 1.
// * No bailout: adc_bailout 0 (whitted's min_weight 0).
// * A transmitting pigment scales ambient and diffuse by 1 - transmit (not
//   phong): the glass's kd 0.02 is diffuse 0.2 with transmit 0.9.
// * The hollow shell is one CSG difference with one interior, so the cavity
//   is outside the object (air) and its surface is crossed like the outer one.
// Render with: povray +Iscenes/bench/seed-twin.pov +W320 +H240 Declare=DEPTH=8
//   -A -D +FN File_Gamma=1.0 +O...   (DEPTH: whitted's trace.max_depth)
#version 3.7;
#ifndef (DEPTH) #declare DEPTH = 8; #end

global_settings {
  max_trace_level DEPTH + 1
  adc_bailout 0
  ambient_light rgb 1   // "ambient": [1, 1, 1]
  assumed_gamma 1.0     // linear, like whitted's PNG
}

camera {
  perspective
  location <0, 1.5, -6>
  look_at <0, 0.8, 0>
  right x * image_width / image_height
  angle 2 * degrees(atan(tan(radians(45 / 2)) * image_width / image_height))
}

background { rgb <0.2, 0.3, 0.8> }

light_source { <4, 6, -3> color rgb 1 }

// mirror: ka 0.1, kd 0.2, ks 0.6, shininess 50, kr 0.8
sphere {
  <-1.2, 1, 0.5>, 1
  pigment { rgb 1 }
  finish { ambient 0.1 diffuse 0.2 phong 0.6 phong_size 50 reflection 0.8 }
}

// glass: shell of thickness 0.1; ka 0, kd 0.02, ks 0.5, shininess 100, kr 0.1, kt 0.9, ior 1.5
difference {
  sphere { <1.2, 1, -0.5>, 1 }
  sphere { <1.2, 1, -0.5>, 0.9 }
  pigment { rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.02 / (1 - 0.9) phong 0.5 phong_size 100 reflection 0.1 }
  interior { ior 1.5 }
}

// the board: unit cells, red and yellow (x negated: the other colour first); ka 0.1, kd 0.8
plane {
  y, 0
  pigment { checker rgb <1, 1, 0>, rgb <1, 0, 0> }
  finish { ambient 0.1 diffuse 0.8 }
}
