// Exercise 2: Phong direct light, I_D.
//
// Goal: the light a point receives directly from the point lights, without
// shadows yet (exercise 3 adds them):
//
//   I_D = ka Ia + sum over lights l of I_l (kd max(0, N.L) + ks max(0, R_L.V)^shininess)
//
//   N    the unit normal, already turned to face the incoming ray
//   L    the unit vector from the point to the light
//   V    -d, towards the viewer
//   R_L  2 (N.L) N - L, L reflected about N
//   A light behind the surface (N.L <= 0) adds nothing, neither diffuse nor
//   specular. x^0 = 1 (pow(0, 0) is undefined in GLSL).
//   I_l does not fall off with distance, and nothing is clamped: I_D may
//   exceed 1 (only the picture written to a file is clamped).
//
// The scene: scene.ambient.rgb (Ia); scene.lights[i].position and
// .color (I_l), i < NUM_LIGHTS; the material m: m.ka (ka),
// m.shininess (shininess), m.kd (kd), m.ks (ks).
// hit.position is the point.
//
// Run it:   whitted view scenes/exercises/phong.json --shader THIS_FILE --depth 0
// Check it: whitted check 2 THIS_FILE

// The tracer (shaders/whitted.frag.glsl) takes these stages from this file
// instead of its own; keep these lines as they are.
#define WHITTED_OWN_SHADE  // phong_specular(), direct_light(), below

// ------------------------------------------------------------ your code --

float phong_specular(float r_dot_v, float shininess) {
    return pow(max(r_dot_v, 0.0), shininess);
}

vec3 direct_light(Hit hit, vec3 N, vec3 d, Material m) {
    vec3 V = -d;
    vec3 color = m.ka * scene.ambient.rgb;
    for (int i = 0; i < NUM_LIGHTS; ++i) {
        vec3 L = normalize(scene.lights[i].position - hit.position);
        float n_dot_l = dot(N, L);
        if (n_dot_l <= 0.0) continue;
        vec3 R = 2.0 * n_dot_l * N - L;
        color += scene.lights[i].color * (m.kd * n_dot_l + m.ks * phong_specular(dot(R, V), m.shininess));
    }
    return color;
}

// ----------------------------------------------------- end of your code --

// Everything else is the tracer's own code (shaders/whitted.frag.glsl).
#include "whitted.frag.glsl"
