in vec3 v_position;
in vec3 v_normal;
in vec2 v_uv;

uniform vec3 u_color;           // diffuse colour (modes 0 and 4; the texture's otherwise)
uniform vec3 u_light_position;  // world space
uniform vec3 u_eye_position;    // world space
uniform float u_shininess;      // Blinn-Phong exponent
uniform int u_mode;             // 0 plain, 1 textured, 2 bump, 3 displacement, 4 mirror
uniform float u_bump_strength;
uniform bool u_shadows;
uniform mat4 u_light_matrix;    // world to shadow-map texture space
uniform vec3 u_light_direction; // unit, from the scene towards the light (the shadow map's view)
uniform float u_shadow_texel;   // 1 / shadow-map size
uniform float u_shadow_texel_world; // m, one shadow-map texel on the ground
uniform sampler2D u_albedo;
uniform sampler2D u_height;
uniform samplerCube u_environment;
uniform sampler2DShadow u_shadow_map;

out vec4 out_color;

// The normal tilted by the height map's slope. The tangent frame comes from the
// screen-space derivatives of position and uv (Schueler's cotangent frame), so
// the mesh needs no tangent attribute.
vec3 bumped(vec3 n) {
  vec3 dp1 = dFdx(v_position), dp2 = dFdy(v_position);
  vec2 duv1 = dFdx(v_uv), duv2 = dFdy(v_uv);
  vec3 dp2perp = cross(dp2, n), dp1perp = cross(n, dp1);
  vec3 t = dp2perp * duv1.x + dp1perp * duv2.x;
  vec3 b = dp2perp * duv1.y + dp1perp * duv2.y;
  float scale = inversesqrt(max(max(dot(t, t), dot(b, b)), 1e-20));
  vec2 texel = 1.0 / vec2(textureSize(u_height, 0));
  // height slope per unit of uv (central differences), scaled to a gentle tilt
  float du = texture(u_height, v_uv + vec2(texel.x, 0.0)).r - texture(u_height, v_uv - vec2(texel.x, 0.0)).r;
  float dv = texture(u_height, v_uv + vec2(0.0, texel.y)).r - texture(u_height, v_uv - vec2(0.0, texel.y)).r;
  vec2 slope = vec2(du / (2.0 * texel.x), dv / (2.0 * texel.y)) * (0.04 * u_bump_strength);
  return normalize(n - (slope.x * t + slope.y * b) * scale);
}

// Fraction of the light reaching this point: 16 taps on a Poisson disk, each a
// hardware-filtered depth comparison, soften the edge over about 16 texels (3.5 cm
// for a 1 m cloth). A kernel that wide would let a tilted surface shadow itself,
// so the lookup starts off the surface, along its normal on the light's side,
// by as much as the kernel climbs across it ("normal offset").
float light_reaching(vec3 geometric_normal) {
  if (!u_shadows) return 1.0;
  const float kernel = 8.0;  // texels
  vec3 n = dot(geometric_normal, u_light_direction) < 0.0 ? -geometric_normal : geometric_normal;
  float cos_t = clamp(dot(n, u_light_direction), 0.0, 1.0);
  float sin_t = sqrt(1.0 - cos_t * cos_t);
  vec3 offset = n * (u_shadow_texel_world * (1.0 + kernel * sin_t));
  vec4 coord = u_light_matrix * vec4(v_position + offset, 1.0);
  vec3 p = coord.xyz / coord.w;
  // beyond the map (its far plane, its sides) nothing casts a shadow
  if (p.z >= 1.0 || any(lessThan(p.xy, vec2(0.0))) || any(greaterThan(p.xy, vec2(1.0)))) return 1.0;
  const vec2 disk[16] = vec2[](
      vec2(-0.942, -0.399), vec2(0.946, -0.769), vec2(-0.094, -0.929), vec2(0.345, 0.294),
      vec2(-0.916, 0.458), vec2(-0.815, -0.879), vec2(-0.383, 0.277), vec2(0.975, 0.756),
      vec2(0.443, -0.975), vec2(0.537, -0.474), vec2(-0.265, -0.419), vec2(0.792, 0.191),
      vec2(-0.242, 0.997), vec2(-0.814, 0.914), vec2(0.200, 0.786), vec2(0.144, -0.141));
#ifdef GL_ES
  // WebGL (the page, often drawn by a software rasteriser): four taps on the
  // disk's rim first (left, top right, bottom, top); where they agree the
  // point is wholly lit or wholly in shadow and the other twelve are skipped
  const int rim[4] = int[](0, 7, 8, 12);
  float rim_lit = 0.0;
  for (int k = 0; k < 4; ++k)
    rim_lit += texture(u_shadow_map, vec3(p.xy + disk[rim[k]] * kernel * u_shadow_texel, p.z - 0.0004));
  if (rim_lit == 0.0 || rim_lit == 4.0) return rim_lit / 4.0;
#endif
  float lit = 0.0;
  for (int k = 0; k < 16; ++k)
    lit += texture(u_shadow_map, vec3(p.xy + disk[k] * kernel * u_shadow_texel, p.z - 0.0004));
  return lit / 16.0;
}

void main() {
  vec3 n = normalize(v_normal);
  vec3 geometric_normal = n;  // before bumping: what the shadow map saw
  vec3 v = normalize(u_eye_position - v_position);
  // both sides lit: shade the side that faces the eye
  if (dot(n, v) < 0.0) n = -n;
  if (u_mode == 2 || u_mode == 3) n = bumped(n);
  vec3 albedo = (u_mode >= 1 && u_mode <= 3) ? texture(u_albedo, v_uv).rgb : u_color;

  vec3 l = normalize(u_light_position - v_position);
  vec3 h = normalize(l + v);  // Blinn's half vector
  float diffuse = max(dot(n, l), 0.0);
  float specular = diffuse > 0.0 ? pow(max(dot(n, h), 0.0), u_shininess) : 0.0;
  float light = light_reaching(geometric_normal);
  vec3 color = 0.18 * albedo + light * (0.82 * diffuse * albedo + 0.25 * specular * vec3(1.0));
  if (u_mode == 4) {
    // mirror: the environment along the reflected ray, more of it at grazing angles (Schlick)
    vec3 reflected = texture(u_environment, reflect(-v, n)).rgb;
    float fresnel = 0.8 + 0.2 * pow(1.0 - max(dot(n, v), 0.0), 5.0);
    color = mix(color, reflected * (0.55 + 0.45 * light), fresnel);
  }
  out_color = vec4(min(color, vec3(1.0)), 1.0);
}
