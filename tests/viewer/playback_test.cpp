// Pacing, framing and history in a real window (docs/viewer.md): the clothsim
// binary under xvfb-run, driven by --keys and --mouse, read back through its
// --summary file, its state and view lines and its screenshots.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "png_image.h"
#include "viewer_process.h"

namespace fs = std::filesystem;

namespace {

#define REQUIRE_XVFB() \
  if (!xvfb_available()) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth)"

nlohmann::json read_summary(const ViewerProcess& r) {
  std::ifstream in(r.dir / "summary.json");
  EXPECT_TRUE(in.good()) << "no summary.json\n" << r.describe();
  return in.good() ? nlohmann::json::parse(in) : nlohmann::json::object();
}

// The lines "PREFIX: ..." the viewer printed, in order.
std::vector<std::string> lines_starting(const ViewerProcess& r, const std::string& prefix) {
  std::vector<std::string> out;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(prefix, 0) == 0) out.push_back(line);
  return out;
}

struct StateLine {
  long simulated_frames = -1;
  unsigned long long steps = 0;
  std::string hash;
};
std::vector<StateLine> state_lines(const ViewerProcess& r) {
  const std::regex re(
      "state: frame=\\d+ simulated_frames=(\\d+) steps=(\\d+) time=\\S+ paused=\\d hash=([0-9a-f]+)");
  std::vector<StateLine> out;
  for (const std::string& line : lines_starting(r, "state: ")) {
    std::smatch m;
    if (std::regex_match(line, m, re)) out.push_back({std::stol(m[1]), std::stoull(m[2]), m[3]});
  }
  return out;
}

struct ViewLine {
  int width = 0, height = 0;
  double free_left = -1;
  bool at_home = false;
};
std::vector<ViewLine> view_lines(const ViewerProcess& r) {
  const std::regex re("view: frame=\\d+ window=(\\d+)x(\\d+) free_left=([0-9.]+) at_home=(\\d)");
  std::vector<ViewLine> out;
  for (const std::string& line : lines_starting(r, "view: ")) {
    std::smatch m;
    if (std::regex_match(line, m, re))
      out.push_back({std::stoi(m[1]), std::stoi(m[2]), std::stod(m[3]), m[4] == "1"});
  }
  return out;
}

std::vector<fs::path> screenshots(const ViewerProcess& r) {
  std::vector<fs::path> out;
  for (const std::string& line : lines_starting(r, "clothsim: screenshot saved to ")) {
    const fs::path p(line.substr(std::string("clothsim: screenshot saved to ").size()));
    out.push_back(p.is_absolute() ? p : r.dir / p);
  }
  return out;
}

}  // namespace

// --- pacing ----------------------------------------------------------------------------

// simulated / wall of a --quit-after run, checked against the wall clock. Where
// the machine fell behind (the pacer dropped time it could not step in its
// budget) the simulated and the dropped time together make up the wall time.
void expect_paced(const nlohmann::json& s, double speed, double quit_after) {
  const double wall = s.at("wall_seconds"), simulated = s.at("simulated_seconds");
  const double dropped = s.at("dropped_seconds");
  const long frames = s.at("simulated_frames");
  EXPECT_GE(wall, quit_after);
  EXPECT_LT(wall, quit_after + 2.0) << "--quit-after did not stop the run on time";
  EXPECT_NEAR(simulated, frames / 90.0, 1e-9);
  EXPECT_NEAR(double(s.at("realtime_factor")), simulated / wall, 1e-12);
  // never ahead of the wall clock (a frame of slack: the last one owed)
  EXPECT_LE(simulated, speed * wall + 1.0 / 90);
  std::printf("speed %g: simulated %.3f s in %.3f s of wall (x%.3f), dropped %.3f s, %ld displayed frames\n",
              speed, simulated, wall, simulated / wall, dropped, long(s.at("displayed_frames")));
  if (dropped == 0.0)
    EXPECT_GE(simulated / wall, 0.85 * speed);
  else  // slower than real time, by what it had to drop
    EXPECT_GE((simulated + dropped) / wall, 0.85 * speed);
}

TEST(ViewerPacing, WallClockPacingKeepsUpWithRealTime) {
  REQUIRE_XVFB();
  const ViewerProcess r = run_viewer_process("-f '" + scene_path("pinned2") +
                                             "' --quit-after 5 --summary summary.json --keys '0:H'");
  ASSERT_EQ(r.rc, 0) << r.describe();
  const nlohmann::json s = read_summary(r);
  EXPECT_EQ(s.at("pacing"), "wall clock");
  expect_paced(s, 1.0, 5.0);
}

TEST(ViewerPacing, HalfSpeedSimulatesHalfTheWallTime) {
  REQUIRE_XVFB();
  const ViewerProcess r = run_viewer_process(
      "-f '" + scene_path("pinned2") + "' --quit-after 4 --speed 0.5 --summary summary.json --keys '0:H'");
  ASSERT_EQ(r.rc, 0) << r.describe();
  expect_paced(read_summary(r), 0.5, 4.0);
}

TEST(ViewerPacing, LockstepAndFramesRunOneSimulatedFramePerDisplayedFrame) {
  REQUIRE_XVFB();
  const ViewerProcess lockstep = run_viewer_process(
      "-f '" + scene_path("pinned2") + "' --lockstep --quit-after 2 --summary summary.json --keys '0:H'");
  ASSERT_EQ(lockstep.rc, 0) << lockstep.describe();
  const nlohmann::json s = read_summary(lockstep);
  EXPECT_EQ(s.at("pacing"), "lockstep");
  EXPECT_GT(long(s.at("displayed_frames")), 0);
  EXPECT_EQ(s.at("simulated_frames"), s.at("displayed_frames"));
  const ViewerProcess frames =
      run_viewer_process("-f '" + scene_path("pinned2") + "' --frames 6 --summary summary.json --keys '0:H'");
  ASSERT_EQ(frames.rc, 0) << frames.describe();
  const nlohmann::json f = read_summary(frames);
  EXPECT_EQ(f.at("displayed_frames"), 6);
  EXPECT_EQ(f.at("simulated_frames"), 6);
  EXPECT_NEAR(double(f.at("simulated_seconds")), 6.0 / 90, 1e-12);
}

TEST(ViewerPacing, BadPacingOptionsExitWith2) {
  const ViewerProcess zero = run_viewer_process("-f '" + scene_path("pinned2") + "' --quit-after 0", false);
  EXPECT_EQ(zero.rc, 2) << zero.describe();
  EXPECT_NE(zero.err.find("--quit-after must be a number of seconds > 0"), std::string::npos)
      << zero.describe();
  const ViewerProcess speed = run_viewer_process("-f '" + scene_path("pinned2") + "' --speed -2", false);
  EXPECT_EQ(speed.rc, 2) << speed.describe();
  EXPECT_NE(speed.err.find("--speed must be a number > 0"), std::string::npos) << speed.describe();
}

// --- framing -----------------------------------------------------------------------------

// The box of the cloth's wireframe pixels (shearing blue, structural white,
// bending orange) right of `from_x`: the panel is left of it.
struct PixelBox {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  long count = 0;
};
PixelBox cloth_box(const PngImage& img, int from_x) {
  PixelBox b;
  for (int y = 0; y < img.height; ++y)
    for (int x = from_x; x < img.width; ++x) {
      const auto c = img.at(x, y);
      const bool blue = c[2] > c[0] + 40 && c[2] > c[1] + 40;
      const bool white = c[0] > 180 && c[1] > 180 && c[2] > 180;
      const bool orange = c[0] > c[2] + 80 && c[1] > c[2] + 40;
      if (!blue && !white && !orange) continue;
      b.x0 = std::min(b.x0, x), b.x1 = std::max(b.x1, x);
      b.y0 = std::min(b.y0, y), b.y1 = std::max(b.y1, y);
      ++b.count;
    }
  return b;
}

class FramingTest : public testing::TestWithParam<std::string> {};

TEST_P(FramingTest, TheClothIsInTheFreePartAtTheStartAndAfterSpace) {
  REQUIRE_XVFB();
  // wireframe; a shot at frame 1 (framed on opening), an orbit drag over
  // frames 2-4, SPACE at frame 6 and a shot then
  const ViewerProcess r = run_viewer_process("-f '" + scene_path(GetParam()) +
                                             "' --frames 7 --keys '0:1,0:VIEW,1:S,5:VIEW,6:SPACE,6:VIEW,6:S'"
                                             " --mouse '2:orbit:700:400,3:move:780:440,4:release'");
  ASSERT_EQ(r.rc, 0) << r.describe();
  const std::vector<ViewLine> views = view_lines(r);
  ASSERT_EQ(views.size(), 3u) << r.describe();
  EXPECT_EQ(views[0].width, 1024);
  EXPECT_EQ(views[0].height, 800);
  EXPECT_EQ(views[0].free_left, 310.0) << "the panel is 290 pixels wide and 10 from each side";
  EXPECT_TRUE(views[0].at_home);
  EXPECT_FALSE(views[1].at_home) << "the orbit drag did not move the camera";
  EXPECT_TRUE(views[2].at_home);
  const std::vector<fs::path> shots = screenshots(r);
  ASSERT_EQ(shots.size(), 2u) << r.describe();
  const int left = int(views[0].free_left);
  for (const fs::path& shot : shots) {
    const PngImage img = PngImage::load(shot);
    const PixelBox b = cloth_box(img, left);
    SCOPED_TRACE(shot.filename().string());
    EXPECT_GT(b.count, 100) << "no cloth in the free part";
    // inside the free part, not touching its edges: nothing of it under the panel or off the window
    EXPECT_GT(b.x0, left + 2);
    EXPECT_LT(b.x1, img.width - 3);
    EXPECT_GT(b.y0, 2);
    EXPECT_LT(b.y1, img.height - 3);
  }
}

INSTANTIATE_TEST_SUITE_P(EveryShippedScene, FramingTest, testing::ValuesIn([] {
                           std::vector<std::string> names;
                           for (const auto& e : fs::directory_iterator(CLOTHSIM_SCENE_DIR))
                             if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
                           std::sort(names.begin(), names.end());
                           return names;
                         }()),
                         [](const testing::TestParamInfo<std::string>& p) { return p.param; });

TEST(ViewerFraming, SpaceFramesAClothThatSpreadOverTheFloorAsItLies) {
  REQUIRE_XVFB();
  // selfCollision falls and folds out past its start's footprint: seen over the
  // whole window (panel hidden), its framing on opening has it over the bottom
  // edge at frame 150; SPACE then frames it as it lies
  const ViewerProcess r = run_viewer_process("-f '" + scene_path("selfCollision") +
                                             "' --frames 151 --keys '0:H,0:1,150:SPACE,150:VIEW,150:S'");
  ASSERT_EQ(r.rc, 0) << r.describe();
  const std::vector<ViewLine> views = view_lines(r);
  const std::vector<fs::path> shots = screenshots(r);
  ASSERT_EQ(views.size(), 1u) << r.describe();
  ASSERT_EQ(shots.size(), 1u) << r.describe();
  const PngImage img = PngImage::load(shots[0]);
  const int left = int(views[0].free_left);
  const PixelBox b = cloth_box(img, left);
  EXPECT_GT(b.count, 100);
  EXPECT_GT(b.x0, left + 2);
  EXPECT_LT(b.x1, img.width - 3);
  EXPECT_GT(b.y0, 2);
  EXPECT_LT(b.y1, img.height - 3);
}

// --- history -----------------------------------------------------------------------------

TEST(ViewerHistory, ScrubbingBackAndResumingGivesTheBitsOfARunThatNeverWentFurther) {
  REQUIRE_XVFB();
  // 20 frames, pause, five frames back (to 15), resume for 10 more (to 25), then a shot after one more
  const ViewerProcess scrubbed = run_viewer_process(
      "-f '" + scene_path("pinned2") +
      "' --frames 33 --keys "
      "'0:H,20:P,20:STATE,21:LEFT,21:LEFT,21:LEFT,21:LEFT,21:LEFT,21:STATE,22:P,32:STATE,32:S'");
  ASSERT_EQ(scrubbed.rc, 0) << scrubbed.describe();
  const std::vector<fs::path> shot_a = screenshots(scrubbed);
  ASSERT_EQ(shot_a.size(), 1u) << scrubbed.describe();
  const PngImage image_a = PngImage::load(shot_a[0]);  // now: the next run clears this test's directory
  const ViewerProcess straight = run_viewer_process("-f '" + scene_path("pinned2") +
                                                    "' --frames 26 --keys '0:H,15:STATE,25:STATE,25:S'");
  ASSERT_EQ(straight.rc, 0) << straight.describe();
  const std::vector<StateLine> a = state_lines(scrubbed), b = state_lines(straight);
  ASSERT_EQ(a.size(), 3u) << scrubbed.describe();
  ASSERT_EQ(b.size(), 2u) << straight.describe();
  EXPECT_EQ(a[0].simulated_frames, 20);
  EXPECT_EQ(a[1].simulated_frames, 15);
  EXPECT_NE(a[1].hash, a[0].hash) << "LEFT did not go back";
  EXPECT_EQ(a[1].hash, b[0].hash) << "frame 15 from the history is not frame 15";
  EXPECT_EQ(a[1].steps, b[0].steps);
  EXPECT_EQ(a[2].simulated_frames, 25);
  EXPECT_EQ(a[2].hash, b[1].hash)
      << "resumed from frame 15, frame 25 differs from a run that never went further";
  EXPECT_EQ(a[2].steps, b[1].steps);
  const std::vector<fs::path> shot_b = screenshots(straight);
  ASSERT_EQ(shot_b.size(), 1u) << straight.describe();
  EXPECT_EQ(fraction_different(image_a, PngImage::load(shot_b[0]), 0), 0.0);
}
