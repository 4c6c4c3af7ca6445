#include "clothsim/point_cache.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

#include "clothsim/errors.h"

namespace clothsim {
namespace {

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("clothsim_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::vector<unsigned char> read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::uint32_t u32_at(const std::vector<unsigned char>& b, std::size_t at, bool big_endian) {
  std::uint32_t v = 0;
  for (int k = 0; k < 4; ++k) {
    const int shift = big_endian ? 24 - 8 * k : 8 * k;
    v |= static_cast<std::uint32_t>(b.at(at + k)) << shift;
  }
  return v;
}
float f32_at(const std::vector<unsigned char>& b, std::size_t at, bool big_endian) {
  return std::bit_cast<float>(u32_at(b, at, big_endian));
}

// A 2 x 2 cloth: four vertices, each state moved to positions we can name.
struct SmallCloth {
  SmallCloth() {
    ClothSpec spec;
    spec.num_width_points = 2;
    spec.num_height_points = 2;
    model = build_cloth_model(spec);
    state = model.initial_state();
  }
  // vertex i at (frame + i, -i, 0.25 frame), time 0.1 frame
  void move_to_frame(int frame) {
    for (int i = 0; i < 4; ++i) state.set(i, {frame + i + 0.0, -i + 0.0, 0.25 * frame});
    state.time = 0.1 * frame;
  }
  ClothModel model;
  ClothState state;
};

TEST(PointCache, Pc2HoldsTheHeaderAndEveryKthFrameAsLittleEndianFloats) {
  const auto dir = fresh_dir("pc2");
  SmallCloth cloth;
  cloth.move_to_frame(0);
  PointCache cache(dir / "c.pc2", PointCacheFormat::pc2, 2, cloth.model, cloth.state);
  for (int f = 1; f <= 5; ++f) {
    cloth.move_to_frame(f);
    EXPECT_EQ(cache.after_frame(cloth.state), f % 2 == 0) << f;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "c.pc2"));  // nothing there before finish()
  cache.finish();
  EXPECT_FALSE(std::filesystem::exists(dir / "c.pc2.tmp"));
  const auto b = read_bytes(dir / "c.pc2");
  ASSERT_EQ(b.size(), 32u + 3 * 4 * 12);  // samples of frames 0, 2, 4
  EXPECT_EQ(std::memcmp(b.data(), "POINTCACHE2\0", 12), 0);
  EXPECT_EQ(u32_at(b, 12, false), 1u);    // version
  EXPECT_EQ(u32_at(b, 16, false), 4u);    // vertices
  EXPECT_EQ(f32_at(b, 20, false), 0.0f);  // start frame
  EXPECT_EQ(f32_at(b, 24, false), 2.0f);  // frames between samples
  EXPECT_EQ(u32_at(b, 28, false), 3u);    // samples
  for (int s = 0; s < 3; ++s) {
    for (int i = 0; i < 4; ++i) {
      const std::size_t at = 32 + (s * 4 + i) * 12;
      EXPECT_EQ(f32_at(b, at, false), 2.0f * s + i);
      EXPECT_EQ(f32_at(b, at + 4, false), -1.0f * i);
      EXPECT_EQ(f32_at(b, at + 8, false), 0.5f * s);
    }
  }
}

TEST(PointCache, MddListsTheSampleTimesThenBigEndianFloats) {
  const auto dir = fresh_dir("mdd");
  SmallCloth cloth;
  cloth.move_to_frame(0);
  PointCache cache(dir / "c.mdd", PointCacheFormat::mdd, 1, cloth.model, cloth.state);
  cloth.move_to_frame(1);
  cache.after_frame(cloth.state);
  cache.finish();
  EXPECT_FALSE(std::filesystem::exists(dir / "c.mdd.tmp"));
  EXPECT_FALSE(std::filesystem::exists(dir / "c.mdd.samples.tmp"));
  const auto b = read_bytes(dir / "c.mdd");
  ASSERT_EQ(b.size(), 8u + 2 * 4 + 2 * 4 * 12);
  EXPECT_EQ(u32_at(b, 0, true), 2u);  // samples
  EXPECT_EQ(u32_at(b, 4, true), 4u);  // vertices
  EXPECT_EQ(f32_at(b, 8, true), 0.0f);
  EXPECT_EQ(f32_at(b, 12, true), 0.1f);
  const std::size_t sample1 = 16 + 4 * 12;
  EXPECT_EQ(f32_at(b, sample1 + 3 * 12, true), 4.0f);  // vertex 3 of frame 1: (4, -3, 0.25)
  EXPECT_EQ(f32_at(b, sample1 + 3 * 12 + 4, true), -3.0f);
  EXPECT_EQ(f32_at(b, sample1 + 3 * 12 + 8, true), 0.25f);
}

TEST(PointCache, AChangedVertexCountIsRefusedAndLeavesNoFile) {
  for (PointCacheFormat format : {PointCacheFormat::pc2, PointCacheFormat::mdd}) {
    const auto dir = fresh_dir("cache_count");
    SmallCloth cloth;
    PointCache cache(dir / "c", format, 1, cloth.model, cloth.state);
    ClothState bigger = cloth.state;
    for (auto& axis : bigger.position) axis.push_back(0.0);
    try {
      cache.after_frame(bigger);
      FAIL() << "a fifth vertex was accepted";
    } catch (const ExportError& e) {
      EXPECT_NE(
          std::string(e.what()).find((dir / "c").string() + ": the cloth now has 5 vertices, the cache 4"),
          std::string::npos)
          << e.what();
    }
    EXPECT_THROW(cache.finish(), ExportError);
    EXPECT_TRUE(std::filesystem::is_empty(dir)) << point_cache_format_name(format);
  }
}

TEST(PointCache, AnUnwritablePathNamesItAndACacheNeverFinishedLeavesNothing) {
  const auto dir = fresh_dir("cache_unwritable");
  SmallCloth cloth;
  try {
    PointCache cache(dir / "missing" / "c.pc2", PointCacheFormat::pc2, 1, cloth.model, cloth.state);
    FAIL() << "a cache in a missing directory was opened";
  } catch (const ExportError& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot write " + (dir / "missing" / "c.pc2").string() + ": No such file or directory");
  }
  {
    PointCache cache(dir / "c.mdd", PointCacheFormat::mdd, 1, cloth.model, cloth.state);
    cache.after_frame(cloth.state);
  }  // an error elsewhere ended the run before finish()
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  EXPECT_THROW(PointCache(dir / "c.pc2", PointCacheFormat::pc2, 0, cloth.model, cloth.state), Error);
}

TEST(PointCache, FinishingReplacesAnOlderCache) {
  const auto dir = fresh_dir("cache_replace");
  { std::ofstream(dir / "c.pc2") << "old"; }
  SmallCloth cloth;
  PointCache cache(dir / "c.pc2", PointCacheFormat::pc2, 1, cloth.model, cloth.state);
  EXPECT_EQ(read_bytes(dir / "c.pc2").size(), 3u);  // the old one stays until the new one is whole
  cache.finish();
  EXPECT_EQ(read_bytes(dir / "c.pc2").size(), 32u + 4 * 12);
}

}  // namespace
}  // namespace clothsim
