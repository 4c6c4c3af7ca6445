#pragma once
// The pictures behind the viewer's textures, computed, not drawn: a checked
// fabric albedo, its height map (one padded cushion per check, woven threads
// on top) and the six faces of a sky cube map. Pure functions of their size,
// so the build regenerates the same PNGs every time (make_textures.cpp).
#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

namespace clothsim::textures {

struct Image {
  int width = 0, height = 0, channels = 0;
  std::vector<std::uint8_t> pixels;  // row-major, top row first
  const std::uint8_t* at(int x, int y) const { return &pixels[(std::size_t(y) * width + x) * channels]; }
};

inline constexpr int checks_per_side = 8;  // checks (and cushions) across one texture tile
inline constexpr std::array<std::uint8_t, 3> check_yellow{238, 196, 64};
inline constexpr std::array<std::uint8_t, 3> check_navy{38, 58, 150};

// RGB, size x size: yellow / navy checks (the top-left one yellow), thread lines darker.
Image fabric_albedo(int size);
// Grey, size x size: 0 on the seams between checks, near 255 at their centres.
Image fabric_height(int size);

// Cube-map faces in OpenGL's order: +x, -x, +y, -y, +z, -z.
inline constexpr std::array<std::string_view, 6> cube_face_names{"px", "nx", "py", "ny", "pz", "nz"};
// The direction (not normalised) a cube-map lookup maps to texel (s, t) in [0, 1]
// of `face` (OpenGL's table 8.19 inverted; t = 0 is the file's top row).
std::array<double, 3> cube_face_direction(int face, double s, double t);
// The sky seen along direction d: blue above, a sun towards the viewer's light,
// a checked ground below.
std::array<std::uint8_t, 3> sky_color(std::array<double, 3> d);
// RGB, size x size: the sky over one face.
Image sky_face(int face, int size);

}  // namespace clothsim::textures
