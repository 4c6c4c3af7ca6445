#include "clothsim/shading.h"

#include <array>

namespace clothsim {
namespace {

constexpr std::array<std::string_view, shading_mode_count> names = {
    "wireframe", "normals", "shaded", "textured", "bump", "displacement", "mirror"};

}  // namespace

std::string_view shading_mode_name(ShadingMode mode) { return names.at(static_cast<std::size_t>(mode)); }

std::optional<ShadingMode> shading_mode_from_name(std::string_view name) {
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k] == name) return static_cast<ShadingMode>(k);
  return std::nullopt;
}

}  // namespace clothsim
