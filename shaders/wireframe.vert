// Wireframe: springs and collider outlines as lines of one flat colour.
in vec3 in_position;
in vec3 in_normal;

uniform mat4 u_model;
uniform mat4 u_view;
uniform mat4 u_projection;

void main() {
  gl_Position = u_projection * u_view * u_model * vec4(in_position, 1.0);
}
