#include "texture_patterns.h"

#include <algorithm>
#include <cmath>

namespace clothsim::textures {
namespace {

constexpr double pi = 3.14159265358979323846;

std::uint8_t to_byte(double v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 255.0))); }

// Woven threads: a fine stripe pattern across both axes, 1 on a thread, 0 between.
double weave(int x, int y, int size) {
  const double threads = 8.0 * checks_per_side;  // threads across one tile
  const double u = (x + 0.5) / size * threads, v = (y + 0.5) / size * threads;
  return 0.25 * (2.0 + std::cos(2 * pi * u) + std::cos(2 * pi * v));
}

}  // namespace

Image fabric_albedo(int size) {
  Image img{size, size, 3, std::vector<std::uint8_t>(std::size_t(size) * size * 3)};
  const int check = std::max(size / checks_per_side, 1);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const bool yellow = ((x / check) + (y / check)) % 2 == 0;
      const auto& c = yellow ? check_yellow : check_navy;
      const double shade = 0.85 + 0.15 * weave(x, y, size);  // threads catch the light
      std::uint8_t* p = &img.pixels[(std::size_t(y) * size + x) * 3];
      for (int k = 0; k < 3; ++k) p[k] = to_byte(c[k] * shade);
    }
  return img;
}

Image fabric_height(int size) {
  Image img{size, size, 1, std::vector<std::uint8_t>(std::size_t(size) * size)};
  const double check = double(size) / checks_per_side;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      // a cushion per check: sin * sin is 0 on the seams and 1 at the centre
      const double fx = std::fmod((x + 0.5) / check, 1.0), fy = std::fmod((y + 0.5) / check, 1.0);
      const double cushion = std::sqrt(std::sin(pi * fx) * std::sin(pi * fy));
      img.pixels[std::size_t(y) * size + x] = to_byte(255.0 * cushion * (0.88 + 0.12 * weave(x, y, size)));
    }
  return img;
}

std::array<double, 3> cube_face_direction(int face, double s, double t) {
  const double sc = 2 * s - 1, tc = 2 * t - 1;
  switch (face) {
    case 0: return {1, -tc, -sc};
    case 1: return {-1, -tc, sc};
    case 2: return {sc, 1, tc};
    case 3: return {sc, -1, -tc};
    case 4: return {sc, -tc, 1};
    default: return {-sc, -tc, -1};
  }
}

std::array<std::uint8_t, 3> sky_color(std::array<double, 3> d) {
  const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  for (double& c : d) c /= n;
  const double horizon[3] = {205, 218, 236}, zenith[3] = {38, 92, 196};
  double rgb[3];
  if (d[1] >= 0) {
    const double a = std::pow(d[1], 0.5);
    // the sun sits where the viewer's light is: up, towards +x and +z
    const double sun_dir[3] = {0.33, 0.83, 0.44};
    const double sun = std::pow(std::max(d[0] * sun_dir[0] + d[1] * sun_dir[1] + d[2] * sun_dir[2], 0.0), 400.0);
    for (int k = 0; k < 3; ++k) rgb[k] = horizon[k] + a * (zenith[k] - horizon[k]) + 255.0 * sun;
  } else {
    // a checked ground: the direction continued down to the plane y = -1
    const double gx = d[0] / -d[1], gz = d[2] / -d[1];
    const bool light = (static_cast<long>(std::floor(gx * 2)) + static_cast<long>(std::floor(gz * 2))) % 2 == 0;
    const double ground[3] = {light ? 150.0 : 86.0, light ? 128.0 : 72.0, light ? 98.0 : 58.0};
    const double haze = std::exp(8.0 * d[1]);  // towards the horizon colour far away
    for (int k = 0; k < 3; ++k) rgb[k] = ground[k] + haze * (horizon[k] - ground[k]);
  }
  return {to_byte(rgb[0]), to_byte(rgb[1]), to_byte(rgb[2])};
}

Image sky_face(int face, int size) {
  Image img{size, size, 3, std::vector<std::uint8_t>(std::size_t(size) * size * 3)};
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const auto c = sky_color(cube_face_direction(face, (x + 0.5) / size, (y + 0.5) / size));
      std::copy(c.begin(), c.end(), &img.pixels[(std::size_t(y) * size + x) * 3]);
    }
  return img;
}

}  // namespace clothsim::textures
