#version 330 core
in vec3 v_position;
in vec3 v_normal;

uniform vec3 u_color;           // diffuse colour of the surface
uniform vec3 u_light_position;  // world space
uniform vec3 u_eye_position;    // world space
uniform float u_shininess;      // Blinn-Phong exponent

out vec4 out_color;

void main() {
  vec3 n = normalize(v_normal);
  vec3 v = normalize(u_eye_position - v_position);
  // both sides lit: shade the side that faces the eye
  if (dot(n, v) < 0.0) n = -n;
  vec3 l = normalize(u_light_position - v_position);
  vec3 h = normalize(l + v);  // Blinn's half vector
  float diffuse = max(dot(n, l), 0.0);
  float specular = diffuse > 0.0 ? pow(max(dot(n, h), 0.0), u_shininess) : 0.0;
  vec3 ambient = 0.18 * u_color;
  vec3 color = ambient + 0.82 * diffuse * u_color + 0.25 * specular * vec3(1.0);
  out_color = vec4(min(color, vec3(1.0)), 1.0);
}
