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

// By hand with exp2/log2, guarding the cases where log2 is not finite.
float phong_specular(float r_dot_v, float shininess) {
    float x = max(0.0, r_dot_v);
    if (shininess == 0.0) return 1.0;
    return x > 0.0 ? exp2(shininess * log2(x)) : 0.0;
}

// R_L.V computed as (mirrored view ray).L: with M = d - 2 (d.N) N,
// M.L = d.L - 2 (d.N)(N.L) = (2 (N.L) N - L).(-d) = R_L.V.
vec3 direct_light(Hit hit, vec3 N, vec3 d, Material m) {
    vec3 mirrored = d - 2.0 * dot(d, N) * N;
    vec3 diffuse = vec3(0.0);
    vec3 specular = vec3(0.0);
    for (int i = NUM_LIGHTS - 1; i >= 0; --i) {
        Light light = scene.lights[i];
        vec3 L = light.position - hit.position;
        if (dot(L, L) == 0.0) continue;
        L = normalize(L);
        float n_dot_l = dot(N, L);
        if (!(n_dot_l > 0.0)) continue;
        diffuse += light.color * n_dot_l;
        specular += light.color * phong_specular(dot(mirrored, L), m.shininess);
    }
    return m.ka * scene.ambient.rgb + m.kd * diffuse + m.ks * specular;
}

// ----------------------------------------------------- end of your code --

// Everything else is the tracer's own code (shaders/whitted.frag.glsl).
#include "whitted.frag.glsl"
