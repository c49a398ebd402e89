// Copies an image texture into the viewport rectangle, scaled by u_scale:
// the viewer uses it to add a frame into its accumulation buffer, and to
// show the running mean on screen (flipped: image row 0 is the top).
uniform sampler2D u_image;
uniform vec2 u_origin;  // viewport rectangle, in window pixels
uniform vec2 u_size;
uniform float u_scale;
uniform int u_flip;     // 1: image row 0 at the top of the rectangle

out vec4 frag_color;

void main() {
    ivec2 tex_size = textureSize(u_image, 0);
    vec2 uv = (gl_FragCoord.xy - u_origin) / u_size;
    ivec2 texel = clamp(ivec2(uv * vec2(tex_size)), ivec2(0), tex_size - 1);
    if (u_flip == 1) texel.y = tex_size.y - 1 - texel.y;
    frag_color = texelFetch(u_image, texel, 0) * u_scale;
}
