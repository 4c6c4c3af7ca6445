#version 330 core
// Shaded: Blinn-Phong with one point light, lit from both sides.
in vec3 in_position;
in vec3 in_normal;

uniform mat4 u_model;
uniform mat4 u_view;
uniform mat4 u_projection;

out vec3 v_position;  // world space
out vec3 v_normal;    // world space

void main() {
  vec4 world = u_model * vec4(in_position, 1.0);
  v_position = world.xyz;
  v_normal = mat3(u_model) * in_normal;
  gl_Position = u_projection * u_view * world;
}
