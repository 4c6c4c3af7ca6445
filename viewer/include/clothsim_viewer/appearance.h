#pragma once
// How the cloth is drawn: the panel's appearance choice and colour.
#include <array>
#include <cstdint>

namespace clothsim {

enum class ShadingMode : std::uint8_t { wireframe = 0, normals = 1, shaded = 2 };

struct Appearance {
  ShadingMode mode = ShadingMode::shaded;
  std::array<float, 3> cloth_color{0.80f, 0.28f, 0.22f};  // linear RGB, 0..1
};

}  // namespace clothsim
