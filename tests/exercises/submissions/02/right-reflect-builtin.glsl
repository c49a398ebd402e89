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
//
// The scene: scene.ambient.rgb (Ia); scene.lights[i].position and
// .color.rgb (I_l), i < NUM_LIGHTS; the material m: m.ka (ka),
// m.shininess (shininess), m.kd (kd), m.ks (ks).
// hit.position is the point.
//
// Run it:   whitted view scenes/exercises/phong.json --shader THIS_FILE --depth 0
// Check it: whitted check 2 THIS_FILE

// The tracer (shaders/whitted.frag.glsl) takes these stages from this file
// instead of its own; keep these lines as they are.
#define WHITTED_OWN_SHADE

// ------------------------------------------------------------ your code --

// max(0, x)^n with x^0 = 1: decide the exponent 0 first, it wins even for x <= 0.
float phong_specular(float r_dot_v, float shininess) {
    if (shininess == 0.0) return 1.0;
    if (r_dot_v <= 0.0) return 0.0;
    return exp2(shininess * log2(min(r_dot_v, 1.0)));
}

vec3 direct_light(Hit hit, vec3 N, vec3 d, Material m) {
    vec3 I = m.ka * scene.ambient.rgb;
    for (int i = 0; i < NUM_LIGHTS; ++i) {
        vec3 to_light = scene.lights[i].position - hit.position;
        float len = length(to_light);
        if (len == 0.0) continue;           // light on the point: no direction
        vec3 L = to_light / len;
        float nl = dot(N, L);
        if (nl > 0.0) {
            vec3 R = reflect(-L, N);        // -L - 2 (N.-L) N = 2 (N.L) N - L
            float spec = phong_specular(dot(R, -d), m.shininess);
            vec3 S = vec3(1.0);
#if HAS_SHADOWS
            Ray sr = Ray(offset_ray(hit.position, N, hit.error), L);
            S = shadow_factor(sr, length(scene.lights[i].position - sr.origin));
#endif
            I += S * scene.lights[i].color * (m.kd * nl + m.ks * spec);
        }
    }
    return I;
}

// ----------------------------------------------------- end of your code --

#include "whitted.frag.glsl"
