// The generated textures: the patterns' properties, and that make_textures
// writes exactly these pixels into the PNGs the viewer reads.
#include "texture_patterns.h"

#include <gtest/gtest.h>
#include <stb_image.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace clothsim::textures {
namespace {

bool same_color(const std::uint8_t* p, const std::array<std::uint8_t, 3>& c, int tolerance) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(int(p[k]) - int(c[k])) > tolerance) return false;
  return true;
}

TEST(TexturePatterns, AlbedoAlternatesYellowAndNavyChecks) {
  const Image img = fabric_albedo(256);
  ASSERT_EQ(img.pixels.size(), 256u * 256u * 3u);
  const int check = 256 / checks_per_side;
  for (int cy = 0; cy < checks_per_side; ++cy)
    for (int cx = 0; cx < checks_per_side; ++cx) {
      const auto& expected = (cx + cy) % 2 == 0 ? check_yellow : check_navy;
      // the weave darkens by at most 15 %
      EXPECT_TRUE(same_color(img.at(cx * check + check / 2, cy * check + check / 2), expected, 40))
          << "check " << cx << "," << cy;
    }
}

TEST(TexturePatterns, HeightIsZeroOnSeamsAndHighInTheChecksAndTiles) {
  const Image h = fabric_height(256);
  ASSERT_EQ(h.channels, 1);
  const int check = 256 / checks_per_side;
  EXPECT_LT(*h.at(0, 100), 40);                    // on a seam
  EXPECT_GT(*h.at(check / 2, check / 2), 200);    // a cushion's centre
  // the tile wraps: the last column matches the first (both next to a seam)
  for (int y = 0; y < 256; y += 17) EXPECT_NEAR(*h.at(0, y), *h.at(255, y), 2) << y;
}

TEST(TexturePatterns, CubeFacesFollowOpenGLsLayoutAndJoinAtTheEdges) {
  // each face's centre looks along its axis
  const std::array<std::array<double, 3>, 6> axes = {
      {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}};
  for (int f = 0; f < 6; ++f) EXPECT_EQ(cube_face_direction(f, 0.5, 0.5), axes[f]) << cube_face_names[f];
  // +x's top row meets +y's right-hand column (both point along +x, +y)
  const auto a = cube_face_direction(0, 0.5, 0.0), b = cube_face_direction(2, 1.0, 0.5);
  for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(a[k], b[k]);
  // the sky is blue above, the ground brownish below
  const Image up = sky_face(2, 32), down = sky_face(3, 32);
  const std::uint8_t* zenith = up.at(16, 16);
  EXPECT_GT(zenith[2], zenith[0] + 80);
  const std::uint8_t* ground = down.at(16, 16);
  EXPECT_GT(ground[0], ground[2]);
}

TEST(TexturePatterns, MakeTexturesWritesThesePixels) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "clothsim_make_textures_test";
  std::filesystem::remove_all(dir);
  ASSERT_EQ(std::system((std::string("'") + MAKE_TEXTURES + "' '" + dir.string() + "'").c_str()), 0);
  auto expect_file = [&](const std::string& name, const Image& expected) {
    int w = 0, h = 0, n = 0;
    unsigned char* data = stbi_load((dir / name).c_str(), &w, &h, &n, expected.channels);
    ASSERT_NE(data, nullptr) << name;
    EXPECT_EQ(w, expected.width);
    EXPECT_EQ(h, expected.height);
    EXPECT_TRUE(std::equal(expected.pixels.begin(), expected.pixels.end(), data)) << name << " differs";
    stbi_image_free(data);
  };
  expect_file("fabric_albedo.png", fabric_albedo(256));
  expect_file("fabric_height.png", fabric_height(256));
  for (int f = 0; f < 6; ++f) expect_file("sky_" + std::string(cube_face_names[f]) + ".png", sky_face(f, 128));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace clothsim::textures
