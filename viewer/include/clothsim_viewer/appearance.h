#pragma once
// How the cloth is drawn: the panel's appearance choices, started from the
// scene's "shading" key (clothsim/shading.h) and edited live.
#include <array>

#include "clothsim/shading.h"

namespace clothsim {

struct Appearance {
  ShadingMode mode = ShadingMode::shaded;
  bool shadows = true;
  float texture_repeat = 1.0f;
  float bump_strength = 1.0f;
  float displacement = 0.015f;                            // m
  std::array<float, 3> cloth_color{0.80f, 0.28f, 0.22f};  // linear RGB, 0..1

  // The scene's choices; the cloth colour stays as the user set it.
  void apply(const ShadingSpec& spec) {
    mode = spec.mode;
    shadows = spec.shadows;
    texture_repeat = static_cast<float>(spec.texture_repeat);
    bump_strength = static_cast<float>(spec.bump_strength);
    displacement = static_cast<float>(spec.displacement);
  }
};

}  // namespace clothsim
