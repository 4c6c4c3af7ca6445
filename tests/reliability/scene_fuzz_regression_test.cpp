// The scene loader in-process, on the inputs the fuzzer found and on its seed
// corpus: each either loads or throws SceneError ("FILE: JSON_PATH: MESSAGE",
// one line). Under the asan preset this replays the corpus with ASan + UBSan.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "clothsim/errors.h"
#include "clothsim/scene.h"

namespace fs = std::filesystem;

namespace {

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Loads `text`; returns the error message, or "" when it loaded.
std::string load_error(const std::string& text) {
  try {
    (void)clothsim::parse_scene(text, "input.json");
    return "";
  } catch (const clothsim::SceneError& e) {
    return e.what();
  }
}

void expect_one_line_scene_error(const std::string& what, const std::string& label) {
  EXPECT_EQ(what.rfind("input.json: ", 0), 0u) << label << ": " << what;
  EXPECT_EQ(what.find('\n'), std::string::npos) << label << ": " << what;
}

std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(SceneFuzzRegression, DeepNestingIsAnErrorNotAStackOverflow) {
  // crash: describe() dumped the offending value with the recursive
  // json::dump(); ~100000 nested arrays overflowed the stack (SIGSEGV).
  const int depth = 500000;
  const std::string nest = std::string(depth, '[') + std::string(depth, ']');
  const char* cl = "\"cloth\": {\"width\": 1, \"height\": 1, \"num_width_points\": 2, \"num_height_points\": 2}";
  const struct {
    std::string text, message_start;
  } cases[] = {
      {"{\"cloth\": " + nest + "}", "input.json: cloth: expected an object, got array [[[["},
      {nest, "input.json: expected a JSON object at the top level, got array [[[["},
      {"{" + std::string(cl) + ", \"description\": " + nest + "}", "input.json: description: expected a string, got array [[[["},
      {"{" + std::string(cl) + ", \"gravity\": " + nest + "}", "input.json: gravity: expected an array of 3 numbers, got array [[[["},
  };
  for (const auto& c : cases) {
    const std::string what = load_error(c.text);
    EXPECT_EQ(what.rfind(c.message_start, 0), 0u) << what.substr(0, 200);
    EXPECT_LT(what.size(), 300u) << "the offending value is shown cut short";
  }
}

TEST(SceneFuzzRegression, NumberOverflowIsASceneError) {
  // crash: 1e999 makes the JSON library throw out_of_range (406), not
  // parse_error; it escaped parse_scene and the CLI exited 1 "unexpected error".
  for (const char* number : {"1e999", "-1e999", "1e400"}) {
    const std::string what = load_error(
        std::string("{\"cloth\": {\"width\": ") + number +
        ", \"height\": 1, \"num_width_points\": 4, \"num_height_points\": 3}}");
    expect_one_line_scene_error(what, number);
    EXPECT_NE(what.find(number), std::string::npos) << what;
  }
}

TEST(SceneFuzzRegression, ControlCharactersInAKeyStayOnOneLine) {
  // fuzzer: an unknown key holding "\n" was copied raw into the message,
  // which then spanned two lines at the front end.
  const std::string what = load_error(
      "{\"cloth\": {\"width\": 1, \"height\": 1, \"num_width_points\": 2, \"num_height_points\": 2, "
      "\"bad\\nkey\\u0007\": 1}}");
  expect_one_line_scene_error(what, "newline key");
  EXPECT_NE(what.find("unknown key"), std::string::npos) << what;
}

TEST(SceneFuzzRegression, EveryCrashInputIsNowASceneError) {
  for (const fs::path& p : files_in(fs::path(CLOTHSIM_RELIABILITY_DATA) / "fuzz_regressions")) {
    const std::string what = load_error(read_bytes(p));
    EXPECT_FALSE(what.empty()) << p << " loaded, but every saved crash input is invalid";
    expect_one_line_scene_error(what, p.string());
  }
}

TEST(SceneFuzzRegression, SeedCorpusLoadsOrFailsCleanly) {
  const std::vector<fs::path> seeds = files_in(CLOTHSIM_FUZZ_CORPUS);
  ASSERT_GT(seeds.size(), 20u);
  int loaded = 0, refused = 0;
  for (const fs::path& p : seeds) {
    const std::string what = load_error(read_bytes(p));
    if (what.empty()) {
      ++loaded;
    } else {
      ++refused;
      expect_one_line_scene_error(what, p.string());
    }
  }
  EXPECT_GT(loaded, 2);
  EXPECT_GT(refused, 20);
}

}  // namespace
