// --export-pc2 / --export-mdd through the clothsim binary: the samples it
// writes, and the errors that leave no file behind.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "cli_process.h"

namespace fs = std::filesystem;
using clothsim::test::clothsim_binary;
using clothsim::test::fresh_temp_dir;
using clothsim::test::read_text;
using clothsim::test::run_process;
using clothsim::test::write_text;

namespace {

const std::string small_scene =
    R"({"cloth": {"width": 1, "height": 1, "num_width_points": 5, "num_height_points": 4}})";

std::uint32_t u32_le(const std::string& b, std::size_t at) {
  std::uint32_t v = 0;
  for (int k = 0; k < 4; ++k)
    v |= static_cast<std::uint32_t>(static_cast<unsigned char>(b.at(at + k))) << (8 * k);
  return v;
}
std::uint32_t u32_be(const std::string& b, std::size_t at) {
  std::uint32_t v = 0;
  for (int k = 0; k < 4; ++k) v = v << 8 | static_cast<unsigned char>(b.at(at + k));
  return v;
}

// vertex `i`'s y in OBJ frame `path`
double obj_y(const fs::path& path, int i) {
  const std::string text = read_text(path);
  std::size_t at = 0;
  for (int v = 0; v <= i; ++v) at = text.find("\nv ", at) + 1;
  double x, y, z;
  std::sscanf(text.c_str() + at, "v %lf %lf %lf", &x, &y, &z);
  return y;
}

TEST(PointCacheCli, BothCachesHoldFrameZeroThenEveryKthFrameAsTheObjSequence) {
  const fs::path dir = fresh_temp_dir("cache_cli");
  write_text(dir / "small.json", small_scene);
  const auto r = run_process(clothsim_binary(),
                             {"--headless", "-f", "small.json", "--frames", "7", "--every", "3",
                              "--export-obj", "obj", "--export-pc2", "c.pc2", "--export-mdd", "c.mdd"},
                             dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string pc2 = read_text(dir / "c.pc2"), mdd = read_text(dir / "c.mdd");
  // samples of frames 0, 3, 6 of 20 vertices
  ASSERT_EQ(pc2.size(), 32u + 3 * 20 * 12);
  EXPECT_EQ(u32_le(pc2, 16), 20u);
  EXPECT_EQ(std::bit_cast<float>(u32_le(pc2, 24)), 3.0f);
  EXPECT_EQ(u32_le(pc2, 28), 3u);
  ASSERT_EQ(mdd.size(), 8u + 3 * 4 + 3 * 20 * 12);
  EXPECT_EQ(u32_be(mdd, 0), 3u);
  EXPECT_NEAR(std::bit_cast<float>(u32_be(mdd, 12)), 3.0 / 90, 1e-7);  // frame 3's time, s
  for (int s = 0; s < 3; ++s) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.obj", 3 * s);
    const float y_obj = static_cast<float>(obj_y(dir / "obj" / name, 7));
    EXPECT_NEAR(std::bit_cast<float>(u32_le(pc2, 32 + (s * 20 + 7) * 12 + 4)), y_obj, 1e-7) << s;
    EXPECT_NEAR(std::bit_cast<float>(u32_be(mdd, 20 + (s * 20 + 7) * 12 + 4)), y_obj, 1e-7) << s;
  }
  EXPECT_FALSE(fs::exists(dir / "c.pc2.tmp"));
  EXPECT_FALSE(fs::exists(dir / "c.mdd.samples.tmp"));
}

TEST(PointCacheCli, AnUnwritableCacheFailsBeforeSteppingAndLeavesNothing) {
  const fs::path dir = fresh_temp_dir("cache_cli_unwritable");
  write_text(dir / "small.json", small_scene);
  write_text(dir / "notes.txt", "a file, not a directory");
  const auto r = run_process(
      clothsim_binary(),
      {"--headless", "-f", "small.json", "--frames", "2", "--export-mdd", "notes.txt/c.mdd"}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("clothsim: cannot write notes.txt/c.mdd: Not a directory\n"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.out, "");  // no summary: nothing was simulated
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  EXPECT_EQ(names.size(), 2u);
}

TEST(PointCacheCli, ATearingSceneSaysWhatTheCacheShowsOfATear) {
  const fs::path dir = fresh_temp_dir("cache_cli_tear");
  write_text(
      dir / "tear.json",
      R"({"cloth": {"width": 1, "height": 1, "num_width_points": 5, "num_height_points": 4, "tear_stretch": 1.5}})");
  const auto r = run_process(
      clothsim_binary(), {"--headless", "-f", "tear.json", "--frames", "1", "--export-pc2", "c.pc2"}, dir);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.err.find("tear.json: the cloth can tear; a point cache keeps every vertex and frame 0's faces"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::exists(dir / "c.pc2"));
}

}  // namespace
