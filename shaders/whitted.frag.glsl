// whitted: a Whitted ray tracer in one fragment shader.
// The host prepends #version and the scene's #defines, then resolves the
// #include lines below (app/gl/shader_source.cpp).

#include "lib/scene.glsl"
#include "lib/ray.glsl"
#include "lib/stats.glsl"
#include "lib/intersect.glsl"
#include "lib/environment.glsl"
#include "lib/shade.glsl"
#include "lib/trace.glsl"

uniform ivec2 u_image_size;   // W, H of the whole image
uniform ivec2 u_tile_origin;  // pixel of this tile's first fragment
uniform int u_aa;             // aa x aa regular grid per pixel
uniform vec2 u_sample_offset; // where in its grid cell each sample sits: 0.5 (the centre) for the
                              // spec's grid; the viewer jitters it to refine the picture

out vec4 frag_color;

// The spec's pinhole camera; (px, py) is the sample position in pixels,
// x to the right, y down from the top row.
Ray primary_ray(vec2 pixel) {
    vec2 ndc = vec2(2.0 * pixel.x / float(u_image_size.x) - 1.0, 1.0 - 2.0 * pixel.y / float(u_image_size.y));
    vec3 dir = scene.cam_forward.xyz + ndc.x * scene.cam_right.xyz + ndc.y * scene.cam_up.xyz;
    return Ray(scene.cam_origin.xyz, normalize(dir));  // 0: positions are camera-relative
}

void main() {
    // Row j = 0 is the top of the image: the host reads rows back in that order.
    ivec2 ij = u_tile_origin + ivec2(gl_FragCoord.xy);
    vec3 sum = vec3(0.0);
    // Some drivers end long loops by force: llvmpipe allows 65535 iterations,
    // shared by every loop of one invocation. A tree cut short leaves rays on
    // the stack (or samples untaken); alpha 0 tells the host, which refuses
    // to pass such a picture off as the model's.
    bool cut_short = false;
    int samples = 0;
    for (int a = 0; a < u_aa; ++a) {
        for (int b = 0; b < u_aa; ++b) {
            vec2 offset = (vec2(a, b) + u_sample_offset) / float(u_aa);
            COUNT_RAY(RAYS_PRIMARY);
            sum += trace(primary_ray(vec2(ij) + offset), 1.0);
            cut_short = cut_short || top > 0 || carried;
            ++samples;
        }
    }
    cut_short = cut_short || samples != u_aa * u_aa;
    frag_color = vec4(sum / float(u_aa * u_aa), cut_short ? 0.0 : 1.0);
}
