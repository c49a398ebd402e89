// Direct light I_D at a hit: ambient plus Phong diffuse and specular from
// every point light, each scaled by its shadow factor S_l.
//
//   I_D = ka Ia + sum_l S_l I_l (kd max(0, N.L) + ks max(0, R_L.V)^shininess)
//
// N faces the incoming ray, V = -d, R_L = 2 (N.L) N - L.
#ifndef WHITTED_OWN_SHADE  // an exercise's file may bring its own (whitted.frag.glsl)
#ifndef WHITTED_HEADLIGHT
float phong_specular(float r_dot_v, float shininess) {
    // pow(0, 0) is undefined in GLSL; the model takes x^0 = 1.
    // R_L.V is clamped to 1 as well: rounding can exceed it, and x^200 amplifies that.
    return shininess == 0.0 ? 1.0 : pow(clamp(r_dot_v, 0.0, 1.0), shininess);
}

vec3 direct_light(Hit hit, vec3 N, vec3 d, Material m) {
    vec3 color = m.ka * scene.ambient.rgb;
    vec3 V = -d;
    for (int i = 0; i < NUM_LIGHTS; ++i) {
        vec3 to_light = scene.lights[i].position - hit.position;
        float dist2 = dot(to_light, to_light);
        vec3 L = to_light * inversesqrt(dist2);
        float n_dot_l = dot(N, L);
        // Nothing from a light on the surface (dist2 = 0: no direction to it,
        // and L is not used) or behind it (both terms are 0). An `if`, not a
        // `continue`: the compiler then unrolls the loop (docs/benchmark.md,
        // "What the shaders' fast paths cost").
        if (dist2 > 0.0 && n_dot_l > 0.0) {
            // The shadow ray leaves on the lit side; it ends at the light.
            Ray shadow = Ray(offset_ray(hit.position, N, hit.error), L);
#if HAS_SHADOWS
            COUNT_RAY(RAYS_SHADOW);
            vec3 S = shadow_factor(shadow, length(scene.lights[i].position - shadow.origin));
#else
            vec3 S = vec3(1.0);  // the viewer's shadows switch is off
#endif
            if (any_positive(S)) {
                vec3 R_L = 2.0 * n_dot_l * N - L;
                vec3 term = m.kd * n_dot_l + m.ks * phong_specular(dot(R_L, V), m.shininess);
                color += S * scene.lights[i].color * term;
            }
        }
    }
    return color;
}
#else
// Exercise 1's shading (WHITTED_HEADLIGHT): no lights yet, only a lamp on
// the camera. A surface is as bright as it faces the viewer, kd * max(0, N.V),
// which shows both where the closest hit is and whether its normal points
// the right way.
vec3 direct_light(Hit hit, vec3 N, vec3 d, Material m) {
    return m.kd * max(0.0, dot(N, -d));
}
#endif  // WHITTED_HEADLIGHT
void whitted_library_shade() {}  // the checker's sign of the tracer's own stage
#endif  // WHITTED_OWN_SHADE
