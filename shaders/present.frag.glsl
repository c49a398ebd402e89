// The viewer's accumulation (app/gl/accumulator.cpp), over the viewport
// rectangle u_origin, u_size:
//   u_mode 0: a pass's samples into the accumulation buffer: rgb * u_scale,
//             alpha u_scale (the samples they stand for; alpha sums to each
//             pixel's count)
//   u_mode 1: each pixel's mean (rgb / alpha) on screen, image row 0 at the
//             top; pixels with no sample yet show the window's background
//   u_mode 2: the same, with the pixels the driver cut short (u_mask) magenta
uniform sampler2D u_image;
uniform sampler2D u_mask;
uniform vec2 u_origin;  // viewport rectangle, in window pixels
uniform vec2 u_size;
uniform float u_scale;
uniform int u_mode;

out vec4 frag_color;

void main() {
    ivec2 tex_size = textureSize(u_image, 0);
    vec2 uv = (gl_FragCoord.xy - u_origin) / u_size;
    ivec2 texel = clamp(ivec2(uv * vec2(tex_size)), ivec2(0), tex_size - 1);
    if (u_mode == 0) {
        frag_color = vec4(texelFetch(u_image, texel, 0).rgb * u_scale, u_scale);
        return;
    }
    texel.y = tex_size.y - 1 - texel.y;
    vec4 sum = texelFetch(u_image, texel, 0);
    if (u_mode == 2 && texelFetch(u_mask, texel, 0).r > 0.5) {
        frag_color = vec4(1.0, 0.0, 1.0, 1.0);
        return;
    }
    frag_color = sum.a > 0.0 ? vec4(sum.rgb / sum.a, 1.0) : vec4(0.08, 0.08, 0.09, 1.0);
}
