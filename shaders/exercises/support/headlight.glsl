// Exercise 1's shading: no lights yet, only a lamp on the camera. A surface
// is as bright as it faces the viewer, kd * max(0, N.V), which shows both
// where the closest hit is and whether its normal points the right way.
vec3 direct_light(Hit hit, vec3 N, vec3 d, Material m) {
    return m.kd * max(0.0, dot(N, -d));
}
