in vec3 v_direction;
uniform samplerCube u_environment;
out vec4 out_color;

void main() {
  out_color = vec4(texture(u_environment, normalize(v_direction)).rgb, 1.0);
}
