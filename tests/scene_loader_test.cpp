#include <gtest/gtest.h>
#include <malloc.h>

#include <fstream>

#include "clothsim/errors.h"
#include "clothsim/scene.h"
#include "clothsim/step.h"
#include "test_support.h"

namespace clothsim {
namespace {

const char* minimal_cloth = R"("cloth": {"width": 1, "height": 1, "num_width_points": 4, "num_height_points": 4})";

std::string with_cloth(const std::string& rest) { return std::string("{") + minimal_cloth + rest + "}"; }

// Parses `json` expecting a SceneError at `path` whose message contains `words`.
void expect_error(const std::string& json, const std::string& path, const std::string& words) {
  try {
    parse_scene(json, "bad.json");
    ADD_FAILURE() << "no error for " << json;
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), "bad.json");
    EXPECT_EQ(e.json_path(), path) << e.what();
    EXPECT_NE(e.message().find(words), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()), "bad.json: " + (path.empty() ? "" : path + ": ") + e.message());
  }
}

TEST(SceneLoader, LoadsTheFiveSeedScenesUnchanged) {
  const Scene pinned2 = test::shipped_scene("pinned2.json");
  EXPECT_EQ(pinned2.cloth.num_width_points, 50);
  EXPECT_EQ(pinned2.cloth.pinned.size(), 2u);
  EXPECT_EQ(pinned2.cloth.pinned[1], (std::array<int, 2>{49, 0}));
  EXPECT_DOUBLE_EQ(pinned2.params.damping, 0.2);
  EXPECT_DOUBLE_EQ(pinned2.params.density, 150.0);
  EXPECT_DOUBLE_EQ(pinned2.params.ks, 5000.0);
  EXPECT_DOUBLE_EQ(pinned2.cloth.thickness, 0.0095);
  EXPECT_TRUE(pinned2.colliders.empty());
  EXPECT_EQ(test::shipped_scene("pinned4.json").cloth.pinned.size(), 4u);
  const Scene sphere = test::shipped_scene("sphere.json");
  ASSERT_EQ(sphere.colliders.spheres.size(), 1u);
  EXPECT_EQ(sphere.colliders.spheres[0].origin, Vec3(0.5, 0.2, 0.5));
  EXPECT_DOUBLE_EQ(sphere.colliders.spheres[0].radius, 0.2);
  EXPECT_DOUBLE_EQ(sphere.colliders.spheres[0].friction, 0.3);
  const Scene plane = test::shipped_scene("plane.json");
  ASSERT_EQ(plane.colliders.planes.size(), 1u);
  EXPECT_EQ(plane.colliders.planes[0].normal, Vec3(0, 1, 0));
  const Scene self = test::shipped_scene("selfCollision.json");
  EXPECT_EQ(self.cloth.orientation, Orientation::vertical);
  EXPECT_EQ(self.params.frames_per_sec, 90);
  EXPECT_EQ(self.params.simulation_steps, 30);
  EXPECT_EQ(self.params.gravity, Vec3(0, -9.8, 0));
}

TEST(SceneLoader, EveryShippedSceneLoadsAndBuilds) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::scene_dir())) {
    if (entry.path().extension() != ".json") continue;
    SCOPED_TRACE(entry.path().string());
    const Scene s = load_scene(entry.path());
    EXPECT_GT(build_cloth_model(s.cloth).particle_count, 0);
    ++count;
  }
  EXPECT_GE(count, 8);
}

TEST(SceneLoader, SelfCollisionModes) {
  const std::pair<const char*, SelfCollisionMode> cases[] = {
      {"true", SelfCollisionMode::point},  {"false", SelfCollisionMode::off},
      {"\"point\"", SelfCollisionMode::point}, {"\"off\"", SelfCollisionMode::off},
      {"\"robust\"", SelfCollisionMode::robust}};
  for (const auto& [value, mode] : cases)
    EXPECT_EQ(parse_scene(with_cloth(std::string(", \"self_collision\": ") + value), "x.json").params.self_collision,
              mode)
        << value;
  EXPECT_EQ(parse_scene(with_cloth(""), "x.json").params.self_collision, SelfCollisionMode::point);  // default
}

TEST(SceneLoader, ArraysOfCollidersAndSimulationKeys) {
  const Scene s = parse_scene(with_cloth(R"(,
    "sphere": [{"origin": [0, 0, 0], "radius": 0.1}, {"origin": [1, 0, 0], "radius": 0.2, "friction": 1}],
    "plane": {"point": [0, -1, 0], "normal": [0, 2, 0]},
    "frames_per_sec": 60, "simulation_steps": 10, "gravity": [0, -1, 0], "seed": 42,
    "self_collision": false)"), "x.json");
  ASSERT_EQ(s.colliders.spheres.size(), 2u);
  EXPECT_DOUBLE_EQ(s.colliders.spheres[1].friction, 1.0);
  EXPECT_DOUBLE_EQ(s.colliders.spheres[0].friction, 0.0);
  EXPECT_EQ(s.colliders.planes[0].normal, Vec3(0, 1, 0));  // normalised
  EXPECT_EQ(s.params.frames_per_sec, 60);
  EXPECT_EQ(s.params.simulation_steps, 10);
  EXPECT_EQ(s.params.gravity, Vec3(0, -1, 0));
  EXPECT_EQ(s.cloth.seed, 42u);
  EXPECT_EQ(s.params.self_collision, SelfCollisionMode::off);
}

// Bytes in use on the heap (glibc): small blocks plus mmapped ones.
std::size_t heap_in_use() {
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;
}

TEST(SceneLoader, MemoryEstimateCoversWhatAGridAllocates) {
  // the loader refuses grids by this estimate before allocating: it must not
  // fall short of what model, state and workspace really take, nor overstate it
  for (int n : {60, 150}) {
    const std::size_t before = heap_in_use();
    ClothSpec spec;
    spec.num_width_points = spec.num_height_points = n;
    const ClothModel model = build_cloth_model(spec);
    const ClothState state = model.initial_state();
    const StepWorkspace ws(model);
    const double used = static_cast<double>(heap_in_use()) - static_cast<double>(before);
    if (used <= 0) GTEST_SKIP() << "this allocator (a sanitizer's) does not report through mallinfo2";
    const double estimate = estimated_memory_bytes(double(n) * n);
    EXPECT_GE(estimate, used) << n << " x " << n;
    EXPECT_LE(estimate, 1.1 * used) << n << " x " << n;
  }
}

TEST(SceneLoaderErrors, UnknownKeys) {
  expect_error(with_cloth(R"(, "spheres": {})"), "spheres", "unknown key");
  expect_error(R"({"cloth": {"width": 1, "height": 1, "num_width_points": 4, "num_height_points": 4, "dampnig": 1}})",
               "cloth.dampnig", "unknown key (expected one of: width, height");
  expect_error(with_cloth(R"(, "sphere": {"origin": [0,0,0], "radius": 1, "colour": 1})"), "sphere.colour",
               "unknown key");
}

TEST(SceneLoaderErrors, MissingRequiredKeys) {
  expect_error("{}", "cloth", "missing required key");
  expect_error(R"({"cloth": {"width": 1, "height": 1, "num_width_points": 4}})", "cloth.num_height_points",
               "missing required key");
  expect_error(with_cloth(R"(, "sphere": {"origin": [0,0,0]})"), "sphere.radius", "missing required key");
  expect_error(with_cloth(R"(, "plane": [{"point": [0,0,0], "normal": [0,1,0]}, {"point": [0,0,0]}])"),
               "plane[1].normal", "missing required key");
}

TEST(SceneLoaderErrors, WrongTypes) {
  expect_error(R"({"cloth": {"width": "1", "height": 1, "num_width_points": 4, "num_height_points": 4}})",
               "cloth.width", "expected a number, got string \"1\"");
  expect_error(R"({"cloth": [1]})", "cloth", "expected an object");
  expect_error(with_cloth(R"(, "sphere": 3)"), "sphere", "expected an object or an array of objects");
  expect_error(with_cloth(R"(, "sphere": {"origin": [0,0], "radius": 1})"), "sphere.origin",
               "expected an array of 3 numbers");
  expect_error(with_cloth(R"(, "gravity": [0, "down", 0])"), "gravity[1]", "expected a number");
  expect_error(with_cloth(R"(, "self_collision": "sometimes")"), "self_collision",
               "expected true, false, \"off\", \"point\" or \"robust\", got string \"sometimes\"");
  expect_error(with_cloth(R"(, "self_collision": 2)"), "self_collision", "expected true, false");
  expect_error(with_cloth(R"(, "seed": -1)"), "seed", "expected a whole number >= 0");
  expect_error(R"([1, 2])", "", "expected a JSON object at the top level");
}

TEST(SceneLoaderErrors, NonFiniteAndOutOfRangeValues) {
  // JSON has no infinity; a number too large for a double is refused by the parser
  expect_error(R"({"cloth": {"width": 1e999, "height": 1, "num_width_points": 4, "num_height_points": 4}})",
               "", "malformed JSON: number overflow parsing '1e999'");
  expect_error(R"({"cloth": {"width": 0, "height": 1, "num_width_points": 4, "num_height_points": 4}})",
               "cloth.width", "expected a number > 0, got 0");
  expect_error(R"({"cloth": {"width": 1, "height": -2, "num_width_points": 4, "num_height_points": 4}})",
               "cloth.height", "expected a number > 0");
  expect_error(R"({"cloth": {"width": 1, "height": 1, "num_width_points": 0, "num_height_points": 4}})",
               "cloth.num_width_points", "expected a whole number from 1 to 100000, got 0");
  expect_error(R"({"cloth": {"width": 1, "height": 1, "num_width_points": 4.5, "num_height_points": 4}})",
               "cloth.num_width_points", "expected a whole number, got 4.5");
  expect_error(R"({"cloth": {"width": 1, "height": 1, "num_width_points": 4, "num_height_points": 4,
                "pinned": [[0, 0], [1, 1], [4, 0]]}})",
               "cloth.pinned[2][0]", "expected a whole number from 0 to 3, got 4");
  expect_error(R"({"cloth": {"width": 1, "height": 1, "num_width_points": 4, "num_height_points": 4,
                "pinned": [[0, 0, 0]]}})",
               "cloth.pinned[0]", "expected [x, y]");
  expect_error(R"({"cloth": {"width": 1, "height": 1, "num_width_points": 4, "num_height_points": 4,
                "damping": 120}})",
               "cloth.damping", "in [0, 100]");
  expect_error(R"({"cloth": {"width": 1, "height": 1, "num_width_points": 4, "num_height_points": 4,
                "orientation": 2}})",
               "cloth.orientation", "expected 0 (horizontal) or 1 (vertical)");
  expect_error(with_cloth(R"(, "plane": {"point": [0,0,0], "normal": [0,0,0]})"), "plane.normal",
               "expected a non-zero vector");
  expect_error(with_cloth(R"(, "sphere": {"origin": [0,0,0], "radius": -0.5})"), "sphere.radius",
               "expected a number > 0, got -0.5");
  expect_error(with_cloth(R"(, "sphere": [{"origin": [0,0,0], "radius": 1, "friction": 1.5}])"),
               "sphere[0].friction", "expected a number in [0, 1], got 1.5");
  expect_error(with_cloth(R"(, "plane": {"point": [0,0,0], "normal": [0,1,0], "friction": -0.1})"),
               "plane.friction", "in [0, 1]");
  expect_error(with_cloth(R"(, "simulation_steps": 0)"), "simulation_steps", "from 1 to 100000");
}

TEST(SceneLoader, ShadingKeyDefaultsAndValues) {
  const Scene plain = parse_scene(with_cloth(""), "plain.json");
  EXPECT_EQ(plain.shading.mode, ShadingMode::shaded);
  EXPECT_TRUE(plain.shading.shadows);
  EXPECT_DOUBLE_EQ(plain.shading.texture_repeat, 1.0);
  EXPECT_TRUE(plain.shading.texture.empty());
  const Scene s = parse_scene(with_cloth(R"(, "shading": {"mode": "displacement", "shadows": false,
      "texture_repeat": 3, "bump_strength": 2.5, "displacement": 0.05})"), "s.json");
  EXPECT_EQ(s.shading.mode, ShadingMode::displacement);
  EXPECT_FALSE(s.shading.shadows);
  EXPECT_DOUBLE_EQ(s.shading.texture_repeat, 3.0);
  EXPECT_DOUBLE_EQ(s.shading.bump_strength, 2.5);
  EXPECT_DOUBLE_EQ(s.shading.displacement, 0.05);
  for (int k = 0; k < shading_mode_count; ++k) {
    const auto mode = static_cast<ShadingMode>(k);
    const Scene m = parse_scene(with_cloth(R"(, "shading": {"mode": ")" + std::string(shading_mode_name(mode)) +
                                           "\"}"),
                                "m.json");
    EXPECT_EQ(m.shading.mode, mode) << shading_mode_name(mode);
  }
}

TEST(SceneLoader, ShadingTextureIsRelativeToTheSceneFile) {
  const auto dir = std::filesystem::temp_directory_path() / "clothsim_shading_texture_test";
  std::filesystem::create_directories(dir / "tex");
  std::ofstream(dir / "tex" / "a.png") << "not checked here: the viewer decodes it";
  const Scene s = parse_scene(with_cloth(R"(, "shading": {"mode": "textured", "texture": "tex/a.png"})"),
                              (dir / "scene.json").string());
  EXPECT_EQ(s.shading.texture, dir / "tex" / "a.png");
  expect_error(with_cloth(R"(, "shading": {"texture": "no_such.png"})"), "shading.texture",
               "cannot find the texture file no_such.png");
  std::filesystem::remove_all(dir);
}

TEST(SceneLoaderErrors, BadShadingValues) {
  expect_error(with_cloth(R"(, "shading": {"mode": "glossy"})"), "shading.mode",
               R"(expected "wireframe", "normals", "shaded", "textured", "bump", "displacement" or "mirror", got string "glossy")");
  expect_error(with_cloth(R"(, "shading": {"mode": 3})"), "shading.mode", "got number 3");
  expect_error(with_cloth(R"(, "shading": {"shadows": "yes"})"), "shading.shadows", "expected true or false");
  expect_error(with_cloth(R"(, "shading": {"texture_repeat": 0})"), "shading.texture_repeat", "in [0.01, 1000]");
  expect_error(with_cloth(R"(, "shading": {"displacement": -1})"), "shading.displacement", "in [0, 1] (m)");
  expect_error(with_cloth(R"(, "shading": {"texture": 7})"), "shading.texture", "expected the path of a PNG file");
  expect_error(with_cloth(R"(, "shading": {"shadow": true})"), "shading.shadow", "unknown key");
  expect_error(with_cloth(R"(, "shading": "mirror")"), "shading", "expected an object");
}

TEST(SceneLoaderErrors, GridTooLargeForMemoryIsRefusedWithTheEstimate) {
  expect_error(R"({"cloth": {"width": 1, "height": 1, "num_width_points": 100000, "num_height_points": 100000}})",
               "cloth.num_width_points", "a 100000 x 100000 grid needs about 8195.6 GiB, more than the limit of 2.0 GiB");
}

TEST(SceneLoaderErrors, MalformedJson) {
  expect_error("{\"cloth\": {\"width\": 1,,}}", "", "malformed JSON: parse error at line 1, column 23: syntax error while parsing object key");
  expect_error("", "", "malformed JSON");
}

TEST(SceneLoaderErrors, MissingFileAndDirectory) {
  try {
    load_scene("/nonexistent/scene.json");
    ADD_FAILURE();
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/scene.json: cannot open the file");
  }
  EXPECT_THROW(load_scene(test::scene_dir()), SceneError);
}

}  // namespace
}  // namespace clothsim
