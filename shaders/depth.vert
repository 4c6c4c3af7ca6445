// Shadow pass: the casters' depth seen from the light.
in vec3 in_position;

uniform mat4 u_model;
uniform mat4 u_light_view_projection;

void main() {
  gl_Position = u_light_view_projection * u_model * vec4(in_position, 1.0);
}
