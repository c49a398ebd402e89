// The viewer's picture on screen (app/gl/accumulator.cpp), over the
// viewport rectangle u_origin, u_size, image row 0 at the top: each pixel's
// mean of its first pass (u_first, the mean of the scene's aa grid, standing
// for u_first_weight samples) and the refinements' samples added up in
// u_sums (alpha counts them). Pixels no pass has drawn yet (u_first's alpha
// -1) show the window's background; with u_highlight, the pixels the driver
// cut short (u_mask) are magenta.
uniform sampler2D u_first;
uniform sampler2D u_sums;
uniform sampler2D u_mask;
uniform vec2 u_origin;  // viewport rectangle, in window pixels
uniform vec2 u_size;
uniform float u_first_weight;
uniform int u_highlight;

out vec4 frag_color;

void main() {
    ivec2 tex_size = textureSize(u_first, 0);
    vec2 uv = (gl_FragCoord.xy - u_origin) / u_size;
    ivec2 texel = clamp(ivec2(uv * vec2(tex_size)), ivec2(0), tex_size - 1);
    texel.y = tex_size.y - 1 - texel.y;
    if (u_highlight == 1 && texelFetch(u_mask, texel, 0).r > 0.5) {
        frag_color = vec4(1.0, 0.0, 1.0, 1.0);
        return;
    }
    vec4 first = texelFetch(u_first, texel, 0);
    vec4 sums = texelFetch(u_sums, texel, 0);
    frag_color = first.a < -0.5 ? vec4(0.08, 0.08, 0.09, 1.0)
                                : vec4((first.rgb * u_first_weight + sums.rgb) / (u_first_weight + sums.a), 1.0);
}
