// Normals: the surface coloured by its world-space normal.
in vec3 in_position;
in vec3 in_normal;

uniform mat4 u_model;
uniform mat4 u_view;
uniform mat4 u_projection;

out vec3 v_normal;

void main() {
  // the model matrices are rotation-free scale + translate, so mat3(u_model) keeps directions
  v_normal = mat3(u_model) * in_normal;
  gl_Position = u_projection * u_view * u_model * vec4(in_position, 1.0);
}
