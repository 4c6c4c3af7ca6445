// Every lit mode (docs/shading.md): Blinn-Phong with one point light, lit from
// both sides; optionally textured, bump mapped, displaced, mirrored, shadowed.
in vec3 in_position;
in vec3 in_normal;
in vec2 in_uv;  // the cloth's; (0, 0) on the colliders, which have no uv buffer

uniform mat4 u_model;
uniform mat4 u_view;
uniform mat4 u_projection;
uniform int u_mode;              // 0 plain, 1 textured, 2 bump, 3 displacement, 4 mirror
uniform float u_texture_repeat;  // tiles across the cloth
uniform float u_displacement;    // m at height 1
uniform sampler2D u_height;

out vec3 v_position;     // world space
out vec3 v_normal;       // world space
out vec2 v_uv;           // texture coordinates, repeat applied

void main() {
  vec4 world = u_model * vec4(in_position, 1.0);
  v_normal = mat3(u_model) * in_normal;
  v_uv = in_uv * u_texture_repeat;
  if (u_mode == 3 && dot(v_normal, v_normal) > 0.0) {
    // displacement: the surface itself rises along its normal where the height map is high
    world.xyz += normalize(v_normal) * (textureLod(u_height, v_uv, 0.0).r * u_displacement);
  }
  v_position = world.xyz;
  gl_Position = u_projection * u_view * world;
}
