// scenes/seed.json for POV-Ray 3.7, for timing whitted against it
// (scripts/povray-compare.sh, docs/benchmark.md). POV-Ray is left-handed,
// whitted right-handed: x is negated so the picture is the same way round.
#version 3.7;

global_settings {
  max_trace_level 8     // trace.max_depth 8
  adc_bailout 1/255     // --min-weight 0.00392
  ambient_light rgb 1   // "ambient": [1, 1, 1]
  assumed_gamma 1.0     // linear, like whitted's PNG (no transfer function)
}

camera {
  perspective
  location <0, 1.5, -6>
  look_at <0, 0.8, 0>
  right x * 4/3
  angle 57.822          // horizontal: 2 atan(tan(45/2) * 4/3), the 45 degree vertical view
}

background { rgb <0.2, 0.3, 0.8> }

light_source { <4, 6, -3> color rgb 1 }

// mirror: ka 0.1, kd 0.2, ks 0.6, shininess 50, kr 0.8
sphere {
  <-1.2, 1, 0.5>, 1
  pigment { rgb 1 }
  finish { ambient 0.1 diffuse 0.2 phong 0.6 phong_size 50 reflection 0.8 }
}

// glass: a hollow shell of thickness 0.1; kd 0.02, ks 0.5, shininess 100, kr 0.1, kt 0.9, ior 1.5
difference {
  sphere { <1.2, 1, -0.5>, 1 }
  sphere { <1.2, 1, -0.5>, 0.9 }
  pigment { rgbt <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.02 phong 0.5 phong_size 100 reflection 0.1 }
  interior { ior 1.5 }
}

// the board: unit cells, red and yellow; ka 0.1, kd 0.8
plane {
  y, 0
  pigment { checker rgb <1, 1, 0>, rgb <1, 0, 0> }
  finish { ambient 0.1 diffuse 0.8 }
}
