// Mirror mode's background: one triangle covering the screen; each pixel looks
// up the cube map along its view ray.
uniform mat4 u_inverse_view_projection;  // clip space to a world direction (no translation)

out vec3 v_direction;

void main() {
  vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
  vec4 far = u_inverse_view_projection * vec4(corner, 1.0, 1.0);
  v_direction = far.xyz / far.w;
  gl_Position = vec4(corner, 1.0, 1.0);
}
