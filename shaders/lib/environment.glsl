// What a ray that hits nothing sees: the panorama, or the background colour.

#if HAS_PANORAMA
// Equirectangular lookup: u = 0.5 + atan2(d.x, -d.z) / 2pi, v = acos(d.y) / pi,
// v = 0 the top row. Bilinear by hand with texelFetch (texel centres at
// (i + 0.5) / W): hardware filtering uses only a few bits for the weights,
// which would not match the double-precision reference.
vec3 panorama(vec3 d) {
    ivec2 size = textureSize(u_panorama, 0);
    // atan(0, 0) is undefined in GLSL: exactly at a pole whitted takes u = 0.5
    // (a convention; the pole's texels differ along u). The CPU reference agrees.
    float u = (d.x == 0.0 && d.z == 0.0) ? 0.5 : 0.5 + atan(d.x, -d.z) / (2.0 * PI);
    // v = acos(d.y) / pi, computed as atan(|d.xz|, d.y): the same angle, but
    // llvmpipe's acos is a coarse polynomial (0.014 mean error on a sky).
    float v = atan(length(d.xz), d.y) / PI;
    vec2 xy = vec2(u, v) * vec2(size) - 0.5;
    vec2 base = floor(xy);
    vec2 f = xy - base;
    // u wraps; base.x is in [-1, W - 1], and % of a negative int is undefined in GLSL.
    int x0 = int(base.x);
    if (x0 < 0) x0 += size.x;
    if (x0 >= size.x) x0 -= size.x;
    int x1 = x0 + 1 == size.x ? 0 : x0 + 1;
    int y0 = clamp(int(base.y), 0, size.y - 1);  // v clamps
    int y1 = clamp(int(base.y) + 1, 0, size.y - 1);
    vec3 top = mix(texelFetch(u_panorama, ivec2(x0, y0), 0).rgb, texelFetch(u_panorama, ivec2(x1, y0), 0).rgb, f.x);
    vec3 bottom = mix(texelFetch(u_panorama, ivec2(x0, y1), 0).rgb, texelFetch(u_panorama, ivec2(x1, y1), 0).rgb, f.x);
    return mix(top, bottom, f.y);
}
#endif

vec3 environment(vec3 d) {
#if HAS_PANORAMA
#if !SPECIALIZED
    if (scene.background.w < 0.5) return scene.background.rgb;  // generic program, no panorama
#endif
    return panorama(d);
#else
    return scene.background.rgb;
#endif
}
