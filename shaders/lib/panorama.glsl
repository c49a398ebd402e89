// Bilinear lookup of the equirectangular panorama at (u, v) in [0, 1]^2, by
// hand with texelFetch (texel centres at (i + 0.5) / W): hardware filtering
// uses only a few bits for the weights, which would not match the
// double-precision reference. u wraps around; v clamps at the poles.

#ifndef WHITTED_OWN_PANORAMA  // an exercise's file may bring its own (whitted.frag.glsl)

vec3 panorama_texels(vec2 uv) {
#if !HAS_PANORAMA
    return scene.background.rgb;  // no panorama: what a ray that hits nothing sees
#else
    ivec2 size = textureSize(u_panorama, 0);
    vec2 xy = uv * vec2(size) - 0.5;
    vec2 base = floor(xy);
    vec2 f = xy - base;
    // base.x is in [-1, W - 1], and % of a negative int is undefined in GLSL.
    int x0 = int(base.x);
    if (x0 < 0) x0 += size.x;
    if (x0 >= size.x) x0 -= size.x;
    int x1 = x0 + 1 == size.x ? 0 : x0 + 1;
    int y0 = clamp(int(base.y), 0, size.y - 1);
    int y1 = clamp(int(base.y) + 1, 0, size.y - 1);
    vec3 top = mix(texelFetch(u_panorama, ivec2(x0, y0), 0).rgb, texelFetch(u_panorama, ivec2(x1, y0), 0).rgb, f.x);
    vec3 bottom = mix(texelFetch(u_panorama, ivec2(x0, y1), 0).rgb, texelFetch(u_panorama, ivec2(x1, y1), 0).rgb, f.x);
    return mix(top, bottom, f.y);
#endif
}
void whitted_library_panorama() {}  // the checker's sign of the tracer's own stage
#endif  // WHITTED_OWN_PANORAMA
