in vec3 v_normal;
out vec4 out_color;

void main() {
  // each component from [-1, 1] to [0, 1], as the original's normal shader
  out_color = vec4(normalize(v_normal) * 0.5 + 0.5, 1.0);
}
