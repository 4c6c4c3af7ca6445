// The headless runner as a user meets it: the clothsim binary run as a child
// process on hostile scenes and hostile output paths. It must exit with 2 (a
// user error, one clear line) or 3 (the simulation became unstable), never
// crash, never write a non-finite number, and never damage what is already there.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_process.h"
#include "clothsim/scene.h"

namespace fs = std::filesystem;
using clothsim::test::clothsim_binary;
using clothsim::test::fresh_temp_dir;
using clothsim::test::has_non_finite_token;
using clothsim::test::ProcessResult;
using clothsim::test::read_text;
using clothsim::test::run_process;
using clothsim::test::write_text;

namespace {

fs::path data(const std::string& name) { return fs::path(CLOTHSIM_RELIABILITY_DATA) / name; }

ProcessResult clothsim(const std::vector<std::string>& args, const fs::path& work) {
  return run_process(clothsim_binary(), args, work);
}

std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// Every regular file below `dir` with its contents, to check nothing changed.
std::vector<std::pair<std::string, std::string>> snapshot(const fs::path& dir) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out.emplace_back(fs::relative(e.path(), dir).string(), read_text(e.path()));
  std::sort(out.begin(), out.end());
  return out;
}

int count_lines(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

std::string last_line(const std::string& text) {
  const std::string t = !text.empty() && text.back() == '\n' ? text.substr(0, text.size() - 1) : text;
  const auto nl = t.rfind('\n');
  return nl == std::string::npos ? t : t.substr(nl + 1);
}

// Every number in a JSON document is finite (nlohmann writes NaN and inf as null,
// so this walks the parsed numbers of our own summary).
bool all_numbers_finite(const nlohmann::json& j) {
  if (j.is_number_float()) return std::isfinite(j.get<double>());
  if (j.is_structured())
    for (const auto& v : j)
      if (!all_numbers_finite(v)) return false;
  return true;
}

bool has_temp_files(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().extension() == ".tmp") return true;
  return false;
}

class HeadlessReliability : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    work = fresh_temp_dir(std::string("rel_") + info->name());
  }
  void TearDown() override { fs::remove_all(work); }
  fs::path work;
};

// --- instability guard -------------------------------------------------------

TEST_F(HeadlessReliability, ExplodingSceneExitsWithCode3AndNamesTheStep) {
  const fs::path out = work / "frames", summary = work / "summary.json";
  const ProcessResult r = clothsim({"--headless", "-f", data("explode.json").string(), "--frames", "200",
                                    "--export-obj", out.string(), "--summary", summary.string()},
                                   work);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("unstable at step "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("try a smaller ks or more simulation_steps"), std::string::npos) << r.err;

  // the summary says what happened and where, and holds no non-finite number
  ASSERT_TRUE(fs::exists(summary));
  const std::string summary_text = read_text(summary);
  EXPECT_FALSE(has_non_finite_token(summary_text)) << summary_text;
  const nlohmann::json s = nlohmann::json::parse(summary_text);
  EXPECT_EQ(s["finite"], false);
  ASSERT_TRUE(s.contains("unstable"));
  const auto step = s["unstable"]["step"].get<std::uint64_t>();
  EXPECT_GT(step, 0u);
  EXPECT_NE(r.err.find("unstable at step " + std::to_string(step) + ":"), std::string::npos) << r.err;
  EXPECT_LT(s["frames"].get<long>(), 200) << "it should stop at the first unstable frame";
  for (const char* key : {"centroid", "lowest_point", "max_stretch"})
    EXPECT_TRUE(s[key].is_null() || !has_non_finite_token(s[key].dump())) << key;

  // every exported frame is finite and complete: vertices, normals, uvs, faces
  const std::vector<fs::path> frames = files_in(out);
  ASSERT_FALSE(frames.empty());
  for (const fs::path& f : frames) {
    EXPECT_EQ(f.extension(), ".obj") << f;
    const std::string obj = read_text(f);
    EXPECT_FALSE(has_non_finite_token(obj)) << f;
    std::istringstream lines(obj);
    int v = 0, faces = 0;
    for (std::string line; std::getline(lines, line);) {
      v += line.rfind("v ", 0) == 0;
      faces += line.rfind("f ", 0) == 0;
    }
    EXPECT_EQ(v, 100) << f;
    EXPECT_EQ(faces, 2 * 9 * 9) << f;
  }
}

TEST_F(HeadlessReliability, ExplodingSceneIsForeseenBeforeTheFirstStep) {
  // ks 1e9 at one step per frame: the stability estimate says so up front, with the way out
  const ProcessResult r =
      clothsim({"--headless", "-f", data("explode.json").string(), "--frames", "5"}, work);
  const std::string first = r.err.substr(0, r.err.find('\n'));
  EXPECT_EQ(first.rfind("clothsim: warning: " + data("explode.json").string() + ": ", 0), 0u) << r.err;
  EXPECT_NE(first.find("past the explicit step's limit 2.00"), std::string::npos) << first;
  EXPECT_NE(first.find("simulation_steps >= "), std::string::npos) << first;
}

TEST_F(HeadlessReliability, StableSceneGivesNoStabilityWarning) {
  const ProcessResult r = clothsim({"--headless", "-f", data("small.json").string(), "--frames", "5"}, work);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
}

TEST_F(HeadlessReliability, ExplodingSceneStdoutSummaryIsValidJson) {
  const ProcessResult r =
      clothsim({"--headless", "-f", data("explode.json").string(), "--frames", "50"}, work);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_FALSE(has_non_finite_token(r.out)) << r.out;
  EXPECT_TRUE(nlohmann::json::accept(r.out)) << r.out;
}

TEST_F(HeadlessReliability, ExplosionWithinAFrameGivesAReadableReason) {
  // the reason is one readable line: no 150-digit "%f" number, no "inf m"
  const ProcessResult r =
      clothsim({"--headless", "-f", data("explode_within_frame.json").string(), "--frames", "100"}, work);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  const std::string line = last_line(r.err);
  EXPECT_NE(line.find("unstable at step "), std::string::npos) << line;
  EXPECT_LT(line.size(), 300u) << line;
  int digits = 0, longest = 0;
  for (char c : line)
    longest = std::max(longest, digits = std::isdigit(static_cast<unsigned char>(c)) ? digits + 1 : 0);
  EXPECT_LE(longest, 12) << line;
  EXPECT_FALSE(has_non_finite_token(line)) << line;
  EXPECT_FALSE(has_non_finite_token(r.out)) << r.out;
}

// --- memory limit -------------------------------------------------------------

TEST_F(HeadlessReliability, GridTooLargeIsRefusedWithTheEstimate) {
  const ProcessResult r =
      clothsim({"--headless", "-f", data("grid_too_large.json").string(), "--frames", "1"}, work);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  // the estimate, in GiB with one decimal, as the library computes it
  char estimate[64];
  std::snprintf(estimate, sizeof estimate, "needs about %.1f GiB",
                clothsim::estimated_memory_bytes(1e10) / (1024.0 * 1024 * 1024));
  EXPECT_NE(r.err.find(estimate), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("100000 x 100000"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("limit of 2.0 GiB"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cloth.num_width_points"), std::string::npos) << r.err;
}

TEST_F(HeadlessReliability, GridOneStepOverTheLimitIsRefused) {
  // the largest square grid whose estimate fits, then one more point per side
  int side = 1;
  while (clothsim::estimated_memory_bytes(double(side + 1) * (side + 1)) <= clothsim::max_scene_memory_bytes)
    ++side;
  EXPECT_GT(clothsim::estimated_memory_bytes(double(side + 1) * (side + 1)),
            clothsim::max_scene_memory_bytes);
  // a grid one row past the limit is refused
  const fs::path scene = work / "over.json";
  write_text(scene,
             "{\"cloth\": {\"width\": 1, \"height\": 1, \"num_width_points\": " + std::to_string(side + 1) +
                 ", \"num_height_points\": " + std::to_string(side + 1) + "}}");
  const ProcessResult r = clothsim({"--headless", "-f", scene.string(), "--frames", "0"}, work);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("GiB"), std::string::npos) << r.err;
}

// --- nothing lost: export directories ----------------------------------------

TEST_F(HeadlessReliability, ExportIntoNonEmptyDirectoryIsRefusedWithoutForce) {
  const fs::path out = work / "frames";
  fs::create_directories(out);
  write_text(out / "notes.txt", "mine, keep me\n");
  write_text(out / "frame_000000.obj", "an earlier export\n");
  const auto before = snapshot(out);

  const ProcessResult r = clothsim(
      {"--headless", "-f", data("small.json").string(), "--frames", "3", "--export-obj", out.string()}, work);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(out.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(out), before) << "a refused export must not touch the directory";
}

TEST_F(HeadlessReliability, ExportIntoNonEmptyDirectoryIsAcceptedWithForce) {
  const fs::path out = work / "frames";
  fs::create_directories(out);
  write_text(out / "notes.txt", "mine, keep me\n");
  write_text(out / "frame_000000.obj", "an earlier export\n");

  const ProcessResult r = clothsim({"--headless", "-f", data("small.json").string(), "--frames", "3",
                                    "--export-obj", out.string(), "--force"},
                                   work);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_text(out / "notes.txt"), "mine, keep me\n") << "--force overwrites frames, nothing else";
  for (int f = 0; f <= 3; ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.obj", f);
    ASSERT_TRUE(fs::exists(out / name)) << name;
    EXPECT_EQ(read_text(out / name).rfind("# clothsim 6 x 5", 0), 0u) << name;
  }
  EXPECT_FALSE(has_temp_files(out));
}

TEST_F(HeadlessReliability, ExportIntoEmptyExistingDirectoryNeedsNoForce) {
  const fs::path out = work / "frames";
  fs::create_directories(out);
  const ProcessResult r = clothsim(
      {"--headless", "-f", data("small.json").string(), "--frames", "2", "--export-obj", out.string()}, work);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(files_in(out).size(), 3u);
}

TEST_F(HeadlessReliability, ExportUnderARegularFileFailsAndLeavesEarlierFilesIntact) {
  // an earlier, successful export
  const fs::path out = work / "frames";
  ProcessResult r = clothsim(
      {"--headless", "-f", data("small.json").string(), "--frames", "2", "--export-obj", out.string()}, work);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto before = snapshot(work);

  // a directory below one of its files cannot exist, even for root
  const fs::path bad = out / "frame_000001.obj" / "sub";
  r = clothsim(
      {"--headless", "-f", data("small.json").string(), "--frames", "2", "--export-obj", bad.string()}, work);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("clothsim: cannot write " + bad.string() + ": ", 0), 0u) << r.err;
  EXPECT_EQ(snapshot(work), before) << "earlier files must be left as they were";
}

TEST_F(HeadlessReliability, ExportPathThatIsARegularFileFails) {
  const fs::path file = work / "not_a_dir";
  write_text(file, "precious\n");
  const ProcessResult r = clothsim(
      {"--headless", "-f", data("small.json").string(), "--frames", "1", "--export-obj", file.string()},
      work);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("not a directory"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(file), "precious\n");
}

// --- nothing lost: the summary file -------------------------------------------

TEST_F(HeadlessReliability, SummaryUnderARegularFileFailsCleanly) {
  const fs::path blocker = work / "blocker";
  write_text(blocker, "precious\n");
  const fs::path out = work / "frames";
  const fs::path bad = blocker / "summary.json";
  const ProcessResult r = clothsim({"--headless", "-f", data("small.json").string(), "--frames", "2",
                                    "--export-obj", out.string(), "--summary", bad.string()},
                                   work);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  // after the progress lines, one line saying what could not be written
  EXPECT_EQ(last_line(r.err).rfind("clothsim: cannot write " + bad.string() + ": ", 0), 0u) << r.err;
  EXPECT_EQ(read_text(blocker), "precious\n");
  // the frames written before the failure are complete, and no temporary is left behind
  EXPECT_EQ(files_in(out).size(), 3u);
  for (const fs::path& f : files_in(out)) EXPECT_EQ(read_text(f).rfind("# clothsim 6 x 5", 0), 0u) << f;
  EXPECT_FALSE(has_temp_files(work));
}

TEST_F(HeadlessReliability, SummaryOverAnExistingFileIsReplacedWhole) {
  const fs::path summary = work / "summary.json";
  write_text(summary, "old\n");
  const ProcessResult r = clothsim(
      {"--headless", "-f", data("small.json").string(), "--frames", "2", "--summary", summary.string()},
      work);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json s = nlohmann::json::parse(read_text(summary));
  EXPECT_EQ(s["frames"], 2);
  EXPECT_EQ(s["finite"], true);
  EXPECT_FALSE(has_temp_files(work));
}

// --- hostile scene files through the front end ---------------------------------

// Every seed of the fuzzer's corpus, every shipped scene and every input the
// fuzzer ever crashed on: exit 0 (runs), 2 (one-line error) or 3 (unstable).
TEST_F(HeadlessReliability, HostileSceneFilesNeverCrashTheBinary) {
  std::vector<fs::path> inputs;
  for (const fs::path& dir : {fs::path(CLOTHSIM_FUZZ_CORPUS), data("fuzz_regressions")})
    for (const auto& e : fs::directory_iterator(dir)) inputs.push_back(e.path());
  std::sort(inputs.begin(), inputs.end());
  ASSERT_GT(inputs.size(), 20u);
  for (const fs::path& in : inputs) {
    const ProcessResult r = clothsim({"--headless", "-f", in.string(), "--frames", "2"}, work);
    EXPECT_FALSE(r.signalled) << in << ": killed by signal " << r.exit_code - 128;
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 2 || r.exit_code == 3)
        << in << ": exit " << r.exit_code << "\n"
        << r.err;
    if (r.exit_code == 2) {
      EXPECT_EQ(count_lines(r.err), 1) << in << ": " << r.err;
      EXPECT_EQ(r.err.rfind("clothsim: " + in.string() + ": ", 0), 0u) << in << ": " << r.err;
    }
    if (r.exit_code != 2) {
      // the printed summary is valid JSON with only finite numbers
      ASSERT_TRUE(nlohmann::json::accept(r.out)) << in << ": " << r.out;
      const nlohmann::json s = nlohmann::json::parse(r.out);
      EXPECT_TRUE(all_numbers_finite(s)) << in << ": " << r.out;
      EXPECT_EQ(s["finite"], r.exit_code == 0) << in;
      for (const char* key : {"centroid", "lowest_point", "max_stretch"})
        EXPECT_FALSE(has_non_finite_token(s[key].dump())) << in << ": " << key;
    }
  }
}

TEST_F(HeadlessReliability, DeeplyNestedSceneIsAnErrorNotAStackOverflow) {
  // regression: the loader's error message dumped the offending value
  // recursively; 100000 levels of [ overflowed the stack (SIGSEGV).
  const int depth = 500000;
  const fs::path scene = work / "deep.json";
  write_text(scene, "{\"cloth\": " + std::string(depth, '[') + std::string(depth, ']') + "}");
  const ProcessResult r = clothsim({"--headless", "-f", scene.string(), "--frames", "1"}, work);
  EXPECT_FALSE(r.signalled) << "killed by signal " << r.exit_code - 128;
  EXPECT_EQ(r.exit_code, 2) << r.err.substr(0, 300);
  EXPECT_EQ(r.err.rfind("clothsim: " + scene.string() + ": cloth: expected an object, got array [[[[", 0), 0u)
      << r.err.substr(0, 300);
}

TEST_F(HeadlessReliability, MissingAndDirectoryScenesAreOneLineErrors) {
  ProcessResult r = clothsim({"--headless", "-f", (work / "nope.json").string(), "--frames", "1"}, work);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "clothsim: " + (work / "nope.json").string() + ": cannot open the file\n");
  r = clothsim({"--headless", "-f", work.string(), "--frames", "1"}, work);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "clothsim: " + work.string() + ": is a directory, not a scene file\n");
}

// Opened, each would block (a FIFO with no writer) or read without end
// (/dev/zero): the loader refuses them from their file type, at once.
TEST_F(HeadlessReliability, MeshObjThatIsNotARegularFileIsAnErrorAtOnce) {
  const fs::path fifo = work / "pipe.obj";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  fs::create_directory(work / "meshes.obj");
  const fs::path scene = work / "mesh.json";
  const std::string not_regular = ": is not a regular file (a device, FIFO or socket), not an OBJ file\n";
  for (const auto& [obj, message] : std::vector<std::pair<std::string, std::string>>{
           {"/dev/zero", "/dev/zero" + not_regular},
           {"pipe.obj", (work / "pipe.obj").string() + not_regular},
           {"meshes.obj", (work / "meshes.obj").string() + ": is a directory, not an OBJ file\n"}}) {
    const std::string cloth =
        R"("cloth": {"width": 1, "height": 1, "num_width_points": 4, "num_height_points": 3})";
    write_text(scene, "{" + cloth + R"(, "mesh": {"obj": ")" + obj + "\"}}");
    const ProcessResult r = clothsim({"--headless", "-f", scene.string(), "--frames", "1"}, work);
    EXPECT_EQ(r.exit_code, 2) << obj;
    EXPECT_EQ(r.err, "clothsim: " + scene.string() + ": mesh.obj: " + message) << obj;
  }
  ProcessResult r = clothsim({"--headless", "-f", "/dev/zero", "--frames", "1"}, work);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "clothsim: /dev/zero: is not a regular file (a device, FIFO or socket), not a scene file\n");
  r = clothsim({"--headless", "-f", fifo.string(), "--frames", "1"}, work);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "clothsim: " + fifo.string() +
                       ": is not a regular file (a device, FIFO or socket), not a scene file\n");
}

// The 200 x 200 fold: its 2 thickness covers the cells but stops only slow approaches.
// The seed's selfCollision scaled to 200 x 200 (thickness 0.0095 x 50 / 200), written into `dir`.
fs::path write_fine_fold(const fs::path& dir) {
  const fs::path scene = dir / "fine_fold.json";
  write_text(
      scene,
      R"({"cloth": {"width": 1, "height": 1, "num_width_points": 200, "num_height_points": 200,)"
      R"( "thickness": 0.002375, "orientation": 1}, "plane": {"point": [0, 0, 0], "normal": [0, 1, 0]}})");
  return scene;
}

TEST_F(HeadlessReliability, FoldThePointTestCannotHoldIsWarnedOfWithTheRemedies) {
  const fs::path scene = write_fine_fold(work);
  const ProcessResult r = clothsim({"--headless", "-f", scene.string(), "--frames", "0"}, work);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("clothsim: warning: " + scene.string() +
                       ": the point self-collision cannot keep this cloth from passing through itself: "),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("use \"self_collision\": \"robust\" or \"solver\": \"xpbd\"\n"), std::string::npos)
      << r.err;
}

TEST_F(HeadlessReliability, TheXpbdSolverTakesTheFoldWithoutTheWarning) {
  const fs::path scene = write_fine_fold(work);
  const ProcessResult r =
      clothsim({"--headless", "-f", scene.string(), "--frames", "1", "--solver", "xpbd"}, work);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(r.out);
  EXPECT_EQ(summary["solver"], "xpbd");
  EXPECT_EQ(summary["steps"], 19);  // the xpbd solver's substeps for this fine, thin cloth: the scene sets none
  EXPECT_EQ(summary["edges_through_triangles"], 0);
}

TEST_F(HeadlessReliability, AnUnknownSolverIsRefusedOnTheCommandLineAndInTheScene) {
  const ProcessResult flag =
      clothsim({"--headless", "-f", data("small.json").string(), "--solver", "euler"}, work);
  EXPECT_EQ(flag.exit_code, 2);
  EXPECT_NE(flag.err.find("--solver"), std::string::npos) << flag.err;
  const fs::path scene = work / "bad_solver.json";
  write_text(scene, R"({"solver": "euler", "cloth": {"width": 1, "height": 1, "num_width_points": 4,)"
                    R"( "num_height_points": 4, "thickness": 0.01, "orientation": 0}})");
  const ProcessResult key = clothsim({"--headless", "-f", scene.string(), "--frames", "1"}, work);
  EXPECT_EQ(key.exit_code, 2);
  EXPECT_EQ(key.err, "clothsim: " + scene.string() +
                         ": solver: expected \"verlet\" or \"xpbd\", got string \"euler\"\n");
  EXPECT_EQ(key.out, "");
}

}  // namespace
