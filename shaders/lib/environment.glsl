// What a ray that hits nothing sees: the panorama, or the background colour.
// (The bilinear lookup itself is lib/panorama.glsl.)

#ifndef WHITTED_OWN_ENVIRONMENT  // an exercise's file may bring its own (whitted.frag.glsl)

#if HAS_PANORAMA
// Where direction d lands on the equirectangular panorama, in [0, 1]^2:
// u = 0.5 + atan2(d.x, -d.z) / 2pi around the horizon, v = acos(d.y) / pi
// from the top row (v = 0, straight up) to the bottom (v = 1, straight down).
vec2 panorama_uv(vec3 d) {
    // atan(0, 0) is undefined in GLSL: exactly at a pole whitted takes u = 0.5
    // (a convention; the pole's texels differ along u). The CPU reference agrees.
    float u = (d.x == 0.0 && d.z == 0.0) ? 0.5 : 0.5 + atan(d.x, -d.z) / (2.0 * PI);
    // v = acos(d.y) / pi, computed as atan(|d.xz|, d.y): the same angle, but
    // llvmpipe's acos is a coarse polynomial (0.014 mean error on a sky).
    float v = atan(length(d.xz), d.y) / PI;
    return vec2(u, v);
}
#endif

vec3 environment(vec3 d) {
#if HAS_PANORAMA
#if !SPECIALIZED
    if (scene.background.w < 0.5) return scene.background.rgb;  // generic program, no panorama
#endif
    return panorama_texels(panorama_uv(d));
#else
    return scene.background.rgb;
#endif
}
void whitted_library_environment() {}  // the checker's sign of the tracer's own stage
#endif  // WHITTED_OWN_ENVIRONMENT
