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

float phong_specular(float r_dot_v, float shininess) {
    float x = max(0.0, r_dot_v);
    if (shininess == 0.0) {
        return 1.0;       // pow(0, 0) is undefined; the model takes x^0 = 1
    }
    return pow(min(x, 1.0), shininess);
}

// Sum the light colours weighted by each term first, apply kd and ks once.
vec3 direct_light(Hit hit, vec3 N, vec3 d, Material m) {
    vec3 diffuse_sum = vec3(0.0);
    vec3 specular_sum = vec3(0.0);
    float n = m.shininess;
    int count = NUM_LIGHTS;
    for (int i = 0; i < count; ++i) {
        Light l = scene.lights[i];
        vec3 to_l = l.position.xyz - hit.position;
        float dist2 = dot(to_l, to_l);
        bool lit = dist2 > 0.0;
        vec3 L = lit ? to_l * inversesqrt(dist2) : vec3(0.0);
        float nl = dot(N, L);
        if (lit && nl > 0.0) {
            vec3 R = 2.0 * nl * N - L;
            diffuse_sum += l.color.rgb * nl;
            specular_sum += l.color.rgb * phong_specular(dot(R, -d), n);
        }
    }
    return m.ka * scene.ambient.rgb + m.kd * diffuse_sum + m.ks * specular_sum;
}

// ----------------------------------------------------- end of your code --

#include "whitted.frag.glsl"
