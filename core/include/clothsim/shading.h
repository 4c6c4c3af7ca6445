#pragma once
// How a scene asks to be drawn: plain values the viewer turns into GL state.
// The core only carries them (parsed from the scene's "shading" key); it has
// no graphics dependency. See docs/shading.md.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string_view>

namespace clothsim {

enum class ShadingMode : std::uint8_t {
  wireframe = 0,     // springs as lines
  normals = 1,       // normal / 2 + 1/2
  shaded = 2,        // Blinn-Phong in the cloth colour
  textured = 3,      // Blinn-Phong with the albedo texture at the cloth's uv
  bump = 4,          // textured, normals perturbed by the height map
  displacement = 5,  // bump, and the vertices moved along the normal by the height map
  mirror = 6,        // reflects the cube-map environment (drawn behind the scene)
};
inline constexpr int shading_mode_count = 7;

// "wireframe", "normals", "shaded", "textured", "bump", "displacement", "mirror".
std::string_view shading_mode_name(ShadingMode mode);
std::optional<ShadingMode> shading_mode_from_name(std::string_view name);

struct ShadingSpec {
  ShadingMode mode = ShadingMode::shaded;
  bool shadows = true;           // shadow map with soft (PCF) edges on the colliders and the cloth
  double texture_repeat = 1.0;   // times the textures tile across the cloth's uv square
  double bump_strength = 1.0;    // scale of the height map's slope in bump / displacement modes
  double displacement = 0.015;   // m, vertex offset at height 1 in displacement mode
  std::filesystem::path texture; // albedo PNG replacing the shipped one (empty: shipped)
};

}  // namespace clothsim
