// The ray inspector's lines: positions already projected by the host.
layout(location = 0) in vec2 a_position;  // normalised device coordinates of the image rectangle
layout(location = 1) in vec3 a_color;
out vec3 v_color;

void main() {
    v_color = a_color;
    gl_Position = vec4(a_position, 0.0, 1.0);
}
