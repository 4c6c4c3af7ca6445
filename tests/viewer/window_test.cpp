// The viewer in a real window: each test runs the clothsim binary under
// xvfb-run with Mesa's software OpenGL, drives it with --keys, and checks the
// screenshots it writes and the state lines it prints.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cctype>
#include <cmath>
#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "clothsim/cloth_metrics.h"
#include "clothsim/scene.h"
#include "clothsim_viewer/mesh_buffers.h"
#include "clothsim_viewer/picking.h"
#include "png_image.h"

namespace fs = std::filesystem;

namespace {

struct StateLine {
  long frame = -1, simulated_frames = -1;
  unsigned long long steps = 0;
  bool paused = false;
  std::string hash;
};

struct ViewerRun {
  int rc = -1;
  std::string out, err;
  fs::path dir;
  std::vector<fs::path> screenshots;  // in the order saved
  std::vector<StateLine> states;
};

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string scene(const std::string& name) { return std::string(CLOTHSIM_SCENE_DIR) + "/" + name + ".json"; }

// Runs clothsim with `args` in a fresh directory named after the test.
// `env` (e.g. "PATH=/stubs") is set for clothsim only, not for xvfb-run.
ViewerRun run_clothsim(const std::string& args, bool with_display = true, const std::string& env = "") {
  const auto* info = testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "." + info->name();
  for (char& c : name)
    if (c == '/') c = '_';
  ViewerRun r;
  r.dir = fs::path(CLOTHSIM_TEST_OUT_DIR) / name;
  fs::remove_all(r.dir);
  fs::create_directories(r.dir);
  std::string cmd = "cd '" + r.dir.string() + "' && ";
  if (with_display) {
    cmd += "LIBGL_ALWAYS_SOFTWARE=1 '" + std::string(CLOTHSIM_XVFB_RUN) + "' -a -s '-screen 0 1280x1024x24' ";
  } else {
    cmd += "env -u DISPLAY -u WAYLAND_DISPLAY ";
  }
  // one stepper thread: OpenMP's spinning threads and llvmpipe's would share the same cores
  if (!env.empty()) cmd += "env " + env + " ";
  cmd += "'" + std::string(CLOTHSIM_BINARY) + "' --threads 1 " + args + " > stdout.txt 2> stderr.txt";
  const int status = std::system(cmd.c_str());
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(r.dir / "stdout.txt");
  r.err = read_file(r.dir / "stderr.txt");
  const std::regex shot("clothsim: screenshot saved to (.*)");
  const std::regex state(
      "state: frame=(\\d+) simulated_frames=(\\d+) steps=(\\d+) time=\\S+ paused=(\\d) hash=([0-9a-f]+)");
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_match(line, m, shot)) {
      const fs::path p(m[1].str());
      r.screenshots.push_back(p.is_absolute() ? p : r.dir / p);
    } else if (std::regex_match(line, m, state)) {
      r.states.push_back({std::stol(m[1]), std::stol(m[2]), std::stoull(m[3]), m[4] == "1", m[5]});
    }
  }
  return r;
}

bool have_xvfb() { return std::string(CLOTHSIM_XVFB_RUN).find("NOTFOUND") == std::string::npos; }

#define REQUIRE_XVFB() \
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth)"

std::string describe(const ViewerRun& r) { return "stdout:\n" + r.out + "\nstderr:\n" + r.err; }

// --- every scene in every mode --------------------------------------------------------

struct SceneMode {
  std::string scene, mode;
};
void PrintTo(const SceneMode& p, std::ostream* os) { *os << p.scene << " " << p.mode; }

class SceneModeTest : public testing::TestWithParam<SceneMode> {};

TEST_P(SceneModeTest, OpensRunsAndSavesARealImage) {
  REQUIRE_XVFB();
  const auto& [scene_name, mode] = GetParam();
  const std::string key = mode == "wireframe" ? "1" : mode == "normals" ? "2" : "3";
  const ViewerRun r = run_clothsim("-f '" + scene(scene_name) + "' --frames 12 --screenshot shot.png --keys '0:H,0:" + key +
                             ",11:STATE'");
  ASSERT_EQ(r.rc, 0) << describe(r);
  // the frames ran: 11 simulated before the press at frame 11
  ASSERT_EQ(r.states.size(), 1u) << describe(r);
  EXPECT_EQ(r.states[0].frame, 11);
  EXPECT_EQ(r.states[0].simulated_frames, 11);
  ASSERT_TRUE(fs::exists(r.dir / "shot.png")) << describe(r);
  const PngImage img = PngImage::load(r.dir / "shot.png");
  EXPECT_EQ(img.width, 1024);
  EXPECT_EQ(img.height, 800);

  // not blank: a good part of the image is not the background
  const auto bg = img.dominant_color();
  EXPECT_GT(fraction_unlike(img, bg, 12), 0.01) << "almost everything is the background colour";
  if (mode == "shaded") {
    // the cloth's terracotta (red well above green and blue) covers part of the view
    EXPECT_GT(fraction_dominated_by(img, 0, 40), 0.02) << "cloth colour missing";
    EXPECT_GT(distinct_colors(img), 20u) << "no lighting";
  } else if (mode == "wireframe") {
    // lines, not a surface: most of the image stays background, springs of all three colours show
    EXPECT_LT(fraction_unlike(img, bg, 12), 0.6);
    EXPECT_GT(fraction_dominated_by(img, 2, 40), 0.001) << "no shearing (blue) lines";
  } else {
    // normals colour the surface: n / 2 + 1/2 is far from grey (a flat cloth is all one hue)
    EXPECT_GT(fraction_saturated(img, 60), 0.02) << "no normal colours";
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllScenes, SceneModeTest,
    testing::ValuesIn([] {
      std::vector<SceneMode> v;
      for (const char* s : {"pinned2", "pinned4", "plane", "sphere", "selfCollision"})
        for (const char* m : {"wireframe", "normals", "shaded"}) v.push_back({s, m});
      return v;
    }()),
    [](const testing::TestParamInfo<SceneMode>& p) { return p.param.scene + "_" + p.param.mode; });

// --- behaviour driven by scripted keys -------------------------------------------------

TEST(ViewerWindow, WireframeChangesWhenASpringTypeIsSwitchedOff) {
  REQUIRE_XVFB();
  // paused so only the toggles change the picture; SHEARING off, on again, then BENDING off
  const ViewerRun r = run_clothsim("-f '" + scene("pinned2") + "' --frames 6 --keys '0:H,0:1,0:P,0:S,1:SHEARING,1:S," +
                             "2:SHEARING,2:S,3:BENDING,3:S'");
  ASSERT_EQ(r.rc, 0) << describe(r);
  ASSERT_EQ(r.screenshots.size(), 4u) << describe(r);
  const PngImage all = PngImage::load(r.screenshots[0]), no_shear = PngImage::load(r.screenshots[1]),
                 again = PngImage::load(r.screenshots[2]), no_bend = PngImage::load(r.screenshots[3]);
  EXPECT_GT(fraction_different(all, no_shear, 20), 0.005);
  EXPECT_LT(fraction_dominated_by(no_shear, 2, 40), 0.2 * fraction_dominated_by(all, 2, 40))
      << "shearing springs (blue) still drawn";
  EXPECT_EQ(fraction_different(all, again, 0), 0.0) << "switching shearing back on should restore the image";
  EXPECT_GT(fraction_different(all, no_bend, 20), 0.001);
}

TEST(ViewerWindow, PauseThenNAdvancesExactlyOneFrame) {
  REQUIRE_XVFB();
  const ViewerRun r = run_clothsim("-f '" + scene("pinned2") + "' --frames 9 --keys '0:H,3:P,4:STATE,4:S,5:N," +
                             "6:STATE,6:S,8:STATE,8:S'");
  ASSERT_EQ(r.rc, 0) << describe(r);
  ASSERT_EQ(r.states.size(), 3u) << describe(r);
  ASSERT_EQ(r.screenshots.size(), 3u) << describe(r);
  const StateLine &before = r.states[0], &after = r.states[1], &later = r.states[2];
  EXPECT_TRUE(before.paused);
  EXPECT_EQ(before.simulated_frames, 3);
  EXPECT_EQ(after.simulated_frames, 4);
  EXPECT_EQ(later.simulated_frames, 4);
  // one frame is steps/frame steps: a third of the three frames before
  EXPECT_EQ(3 * (after.steps - before.steps), before.steps);
  EXPECT_NE(before.hash, after.hash);
  EXPECT_EQ(after.hash, later.hash);
  const PngImage a = PngImage::load(r.screenshots[0]), b = PngImage::load(r.screenshots[1]),
                 c = PngImage::load(r.screenshots[2]);
  EXPECT_GT(fraction_different(a, b, 0), 0.0) << "N did not move the cloth on screen";
  EXPECT_EQ(fraction_different(b, c, 0), 0.0) << "the cloth moved while paused";
}

TEST(ViewerWindow, RestartRestoresTheStartPositions) {
  REQUIRE_XVFB();
  const ViewerRun r = run_clothsim("-f '" + scene("sphere") + "' --frames 8 --keys '0:H,0:P,0:STATE,0:S,1:P," +
                             "5:P,5:STATE,6:R,6:STATE,6:S'");
  ASSERT_EQ(r.rc, 0) << describe(r);
  ASSERT_EQ(r.states.size(), 3u) << describe(r);
  ASSERT_EQ(r.screenshots.size(), 2u) << describe(r);
  EXPECT_EQ(r.states[0].steps, 0u);
  EXPECT_EQ(r.states[1].simulated_frames, 4);
  EXPECT_NE(r.states[1].hash, r.states[0].hash);
  EXPECT_EQ(r.states[2].steps, 0u);
  EXPECT_EQ(r.states[2].hash, r.states[0].hash) << "R did not restore the start positions";
  EXPECT_EQ(fraction_different(PngImage::load(r.screenshots[0]), PngImage::load(r.screenshots[1]), 0), 0.0);
}

// tear.json after 46 frames: torn, the grey ball shows through the hole; with
// tear_stretch 0 the same cloth drapes over it, all terracotta. R brings the
// whole cloth back, to the pixel.
TEST(ViewerWindow, TearSceneShowsTheBallThroughTheTornClothUntilRestart) {
  REQUIRE_XVFB();
  // shots of one frame are all saved after it is drawn: the restart gets a frame of its own
  const std::string keys = " --frames 49 --keys '0:H,0:P,0:S,1:P,47:P,47:S,48:R,48:S'";
  const ViewerRun torn = run_clothsim("-f '" + scene("tear") + "'" + keys);
  ASSERT_EQ(torn.rc, 0) << describe(torn);
  ASSERT_EQ(torn.screenshots.size(), 3u) << describe(torn);
  // loaded now: the second run reuses (and clears) this test's directory
  const PngImage start = PngImage::load(torn.screenshots[0]), hole = PngImage::load(torn.screenshots[1]),
                 restarted = PngImage::load(torn.screenshots[2]);
  const fs::path intact_scene = fs::path(CLOTHSIM_TEST_OUT_DIR) / "tear_off.json";
  std::string text = read_file(scene("tear"));
  const std::string on = "\"tear_stretch\": 1.08";
  ASSERT_NE(text.find(on), std::string::npos);
  text.replace(text.find(on), on.size(), "\"tear_stretch\": 0");
  std::ofstream(intact_scene) << text;
  const ViewerRun intact = run_clothsim("-f '" + intact_scene.string() + "'" + keys);
  ASSERT_EQ(intact.rc, 0) << describe(intact);
  ASSERT_EQ(intact.screenshots.size(), 3u) << describe(intact);
  const PngImage draped = PngImage::load(intact.screenshots[1]);
  // where the ball's top is seen (x 440..590, y 420..480 of 1024 x 800): cloth colour, or not
  auto cloth_over_ball = [](const PngImage& img) {
    int red = 0, all = 0;
    for (int y = 420; y < 480; ++y)
      for (int x = 440; x < 590; ++x, ++all) {
        const auto c = img.at(x, y);
        red += c[0] > c[1] + 40 && c[0] > c[2] + 40;
      }
    return double(red) / all;
  };
  const double torn_over = cloth_over_ball(hole), intact_over = cloth_over_ball(draped);
  std::printf("cloth colour over the ball: %.3f torn, %.3f intact; in the whole image %.3f torn, %.3f intact\n",
              torn_over, intact_over, fraction_dominated_by(hole, 0, 40), fraction_dominated_by(draped, 0, 40));
  EXPECT_GT(intact_over, 0.9) << "the intact cloth should cover the ball";
  EXPECT_LT(torn_over, 0.6) << "no hole over the ball";
  EXPECT_GT(fraction_dominated_by(hole, 0, 40), 0.05) << "the torn cloth should still cover much of the view";
  EXPECT_EQ(fraction_different(start, restarted, 0), 0.0) << "R did not bring the torn triangles back";
}

TEST(ViewerWindow, RecordSavesEveryFrame) {
  REQUIRE_XVFB();
  const ViewerRun r = run_clothsim("-f '" + scene("plane") + "' --frames 3 --record rec");
  ASSERT_EQ(r.rc, 0) << describe(r);
  for (const char* f : {"frame_000000.png", "frame_000001.png", "frame_000002.png"})
    EXPECT_TRUE(fs::exists(r.dir / "rec" / f)) << f;
  EXPECT_FALSE(fs::exists(r.dir / "rec" / "frame_000003.png"));
}

TEST(ViewerWindow, PanelIsDrawnUnlessHidden) {
  REQUIRE_XVFB();
  // ImGui shows an auto-sized window from its second frame on
  const ViewerRun r = run_clothsim("-f '" + scene("pinned2") + "' --frames 4 --keys '0:P,2:S,3:H,3:S'");
  ASSERT_EQ(r.rc, 0) << describe(r);
  ASSERT_EQ(r.screenshots.size(), 2u) << describe(r);
  const PngImage with = PngImage::load(r.screenshots[0]), without = PngImage::load(r.screenshots[1]);
  EXPECT_GT(fraction_different(with, without, 10), 0.02) << "no settings panel in the window";
}

TEST(ViewerWindow, EscQuitsWithExitCode0) {
  REQUIRE_XVFB();
  const ViewerRun r = run_clothsim("-f '" + scene("pinned2") + "' --frames 500 --keys '1:STATE,2:ESC,3:STATE'");
  EXPECT_EQ(r.rc, 0) << describe(r);
  ASSERT_EQ(r.states.size(), 1u) << "frames ran after ESC\n" << describe(r);
  EXPECT_NE(r.err.find("after the last frame"), std::string::npos) << describe(r);
}

// --- the mouse, driven by --mouse (docs/motion.md) ------------------------------------------

using clothsim::Vec3;

// The camera as the viewer frames a scene when it opens it with the panel hidden, and the 1024 x 800 window.
struct SceneView {
  clothsim::Scene scene;
  clothsim::ClothModel model;
  clothsim::ClothState start;
  clothsim::OrbitCamera camera;
  explicit SceneView(const std::string& name)
      : scene(clothsim::load_scene(::scene(name))),
        model(clothsim::build_cloth_model(scene.cloth)),
        start(model.initial_state()) {
    // as App::show_new_scene, then reframed for the whole window when "0:H" hides the panel
    const clothsim::Aabb box = clothsim::framing_box(start, scene.colliders);
    camera.frame(box.lo, box.hi, clothsim::cloth_size(model), clothsim::ViewArea{1024, 800, 0});
  }
  // The pixel where the camera draws p.
  std::pair<int, int> pixel(const Vec3& p) const {
    const Eigen::Vector4d clip = camera.projection_matrix(1024.0 / 800.0) * camera.view_matrix() * p.homogeneous();
    return {int(std::lround((clip.x() / clip.w() + 1) / 2 * 1024)),
            int(std::lround((1 - clip.y() / clip.w()) / 2 * 800))};
  }
  clothsim::Ray ray(double x, double y) const { return clothsim::camera_ray(camera, x, y, 1024, 800); }
};

// The numbers of the first "mouse: WHAT ..." line: its integer field and its vectors, in order.
struct MouseLine {
  long index = -1;
  std::vector<Vec3> vectors;
};
std::vector<MouseLine> mouse_lines(const ViewerRun& r, const std::string& what) {
  std::vector<MouseLine> out;
  const std::regex line("mouse: " + what + " \\w+=(\\S+)(.*)");
  const std::regex vec("=(-?[0-9.]+),(-?[0-9.]+),(-?[0-9.]+)");
  std::istringstream lines(r.out);
  for (std::string l; std::getline(lines, l);) {
    std::smatch m;
    if (!std::regex_match(l, m, line)) continue;
    MouseLine ml;
    if (std::isdigit(static_cast<unsigned char>(m[1].str()[0]))) ml.index = std::stol(m[1]);
    const std::string rest = m[2];
    for (auto it = std::sregex_iterator(rest.begin(), rest.end(), vec); it != std::sregex_iterator(); ++it)
      ml.vectors.emplace_back(std::stod((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3]));
    out.push_back(ml);
  }
  return out;
}

std::string at(const std::pair<int, int>& px) { return std::to_string(px.first) + ":" + std::to_string(px.second); }

TEST(ViewerMouse, ShiftDragGrabsTheVertexUnderTheCursorAndPullsItToTheCursor) {
  REQUIRE_XVFB();
  const SceneView view("pinned2");
  const int vertex = view.model.index(25, 30);
  const auto px = view.pixel(view.start.get(vertex));
  const std::pair<int, int> to{px.first + 60, px.second - 80};
  // frame 1: the camera has framed the scene
  const ViewerRun r = run_clothsim("-f '" + scene("pinned2") + "' --frames 8 --keys '0:H' --mouse '1:grab:" + at(px) +
                                   ",2:move:" + at(to) + ",7:release'");
  ASSERT_EQ(r.rc, 0) << describe(r);
  const auto grabs = mouse_lines(r, "grab"), releases = mouse_lines(r, "release");
  ASSERT_EQ(grabs.size(), 1u) << describe(r);
  ASSERT_EQ(releases.size(), 1u) << describe(r);
  EXPECT_EQ(grabs[0].index, vertex) << describe(r);
  // the target: the cursor's ray on the plane through the grabbed point facing the camera
  const Vec3 grabbed = grabs[0].vectors.at(0);
  const auto want = clothsim::ray_plane_point(view.ray(to.first, to.second), grabbed, view.camera.forward());
  ASSERT_TRUE(want);
  const Vec3 position = releases[0].vectors.at(0), target = releases[0].vectors.at(1);
  EXPECT_NEAR((target - *want).norm(), 0, 1e-6) << describe(r);
  EXPECT_NEAR((position - target).norm(), 0, 1e-8) << "the held vertex is not at the cursor\n" << describe(r);
  EXPECT_GT((position - grabbed).norm(), 0.1);
}

TEST(ViewerMouse, ShiftRightClickPinsAVertexWhichThenStaysPut) {
  REQUIRE_XVFB();
  const SceneView view("pinned2");
  const int vertex = view.model.index(40, 20);
  const auto px = view.pixel(view.start.get(vertex));
  const ViewerRun r = run_clothsim("-f '" + scene("pinned2") + "' --frames 30 --keys '0:H,29:S' --mouse '1:pin:" +
                                   at(px) + ",28:pin:" + at(px) + "'");
  ASSERT_EQ(r.rc, 0) << describe(r);
  const auto pins = mouse_lines(r, "pin");
  ASSERT_EQ(pins.size(), 2u) << describe(r);
  EXPECT_EQ(pins[0].index, vertex);
  EXPECT_EQ(pins[1].index, vertex) << "the second click should find the pinned vertex where it was";
  EXPECT_NE(r.out.find("pinned=1"), std::string::npos);
  EXPECT_NE(r.out.find("pinned=0"), std::string::npos);
  EXPECT_EQ(pins[0].vectors.at(0), pins[1].vectors.at(0)) << "the pinned vertex moved\n" << describe(r);
}

TEST(ViewerMouse, ShiftDragMovesTheColliderUnderTheCursor) {
  REQUIRE_XVFB();
  const SceneView view("sphere");
  const clothsim::Sphere& sphere = view.scene.colliders.spheres.at(0);
  const auto px = view.pixel(sphere.origin);
  // ten frames of 10 pixels to the right, then let go
  std::string mouse = "1:grab:" + at(px);
  for (int k = 1; k <= 10; ++k) mouse += "," + std::to_string(1 + k) + ":move:" + at({px.first + 10 * k, px.second});
  mouse += ",12:release";
  const ViewerRun r = run_clothsim("-f '" + scene("sphere") + "' --frames 14 --keys '0:H,13:S' --mouse '" + mouse + "'");
  ASSERT_EQ(r.rc, 0) << describe(r);
  const auto grabs = mouse_lines(r, "grab"), releases = mouse_lines(r, "release");
  ASSERT_EQ(grabs.size(), 1u) << describe(r);
  ASSERT_EQ(releases.size(), 1u) << describe(r);
  EXPECT_NE(r.out.find("grab collider=sphere[0]"), std::string::npos) << describe(r);
  // the grabbed surface point follows the cursor on the plane facing the camera
  const clothsim::Ray first = view.ray(px.first, px.second);
  const Vec3 hit = first.at(*clothsim::ray_hit(first, sphere));
  const Vec3 end = *clothsim::ray_plane_point(view.ray(px.first + 100, px.second), hit, view.camera.forward());
  const Vec3 q0 = *clothsim::ray_plane_point(first, hit, view.camera.forward());
  EXPECT_NEAR((releases[0].vectors.at(0) - (sphere.origin + end - q0)).norm(), 0, 1e-6) << describe(r);
  EXPECT_GT((end - q0).norm(), 0.05);
}

// --- the shading modes (docs/shading.md) ----------------------------------------------

// Pixels in the albedo's yellow (red and green well above blue) and navy (blue well above both).
double fraction_yellow(const PngImage& img) {
  long n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const auto c = img.at(x, y);
      n += c[0] > c[2] + 60 && c[1] > c[2] + 40;
    }
  return double(n) / (double(img.width) * img.height);
}
double fraction_navy(const PngImage& img) { return fraction_dominated_by(img, 2, 40); }

// quilt.json paused at frame 10 (the cloth held still), then one screenshot per
// group of keys, a frame each (S saves the frame it is pressed in, after drawing it).
ViewerRun quilt_shots(const std::vector<std::string>& groups) {
  std::string keys = "0:H,10:P";
  long frame = 11;
  for (const std::string& group : groups) {
    std::istringstream items(group);
    // (appended piece by piece: GCC 12 warns falsely, -Wrestrict, on "," + s + ":" + key here)
    const std::string at = "," + std::to_string(frame++) + ":";
    for (std::string key; std::getline(items, key, ',');) keys.append(at).append(key);
    keys.append(at).append("S");
  }
  return run_clothsim("-f '" + scene("quilt") + "' --frames " + std::to_string(frame) + " --keys '" + keys + "'");
}

TEST(ShadingModes, TexturedShowsTheFabricChecksAndShadedDoesNot) {
  REQUIRE_XVFB();
  const ViewerRun r = quilt_shots({"3", "4"});
  ASSERT_EQ(r.rc, 0) << describe(r);
  ASSERT_EQ(r.screenshots.size(), 2u) << describe(r);
  const PngImage shaded = PngImage::load(r.screenshots[0]), textured = PngImage::load(r.screenshots[1]);
  // (the cloth covers about 6% of the view, the floor under it framed too; shaded shows 10x less of either)
  EXPECT_GT(fraction_yellow(textured), 0.02) << "no yellow checks";
  EXPECT_GT(fraction_navy(textured), 0.02) << "no navy checks";
  // the terracotta cloth has neither
  EXPECT_LT(fraction_yellow(shaded), 0.002);
  EXPECT_LT(fraction_navy(shaded), 0.002);
}

TEST(ShadingModes, BumpAndDisplacementChangeTheTexturedImage) {
  REQUIRE_XVFB();
  const ViewerRun r = quilt_shots({"4", "5", "6"});
  ASSERT_EQ(r.rc, 0) << describe(r);
  ASSERT_EQ(r.screenshots.size(), 3u) << describe(r);
  const PngImage textured = PngImage::load(r.screenshots[0]), bump = PngImage::load(r.screenshots[1]),
                 displaced = PngImage::load(r.screenshots[2]);
  // bump tilts the shading inside the cloth; the checks stay
  EXPECT_GT(fraction_different(textured, bump, 12), 0.03);
  EXPECT_GT(fraction_yellow(bump), 0.015);
  EXPECT_GT(fraction_navy(bump), 0.015);
  // displacement also moves the surface: the silhouette changes
  EXPECT_GT(fraction_different(bump, displaced, 12), 0.01);
}

TEST(ShadingModes, MirrorReflectsTheSkyAndShowsItBehind) {
  REQUIRE_XVFB();
  const ViewerRun r = quilt_shots({"3", "7"});
  ASSERT_EQ(r.rc, 0) << describe(r);
  ASSERT_EQ(r.screenshots.size(), 2u) << describe(r);
  const PngImage shaded = PngImage::load(r.screenshots[0]), mirror = PngImage::load(r.screenshots[1]);
  const auto bg = shaded.dominant_color();
  // the plain background (a good part of the shaded view) is replaced by the sky cube map
  EXPECT_LT(1.0 - fraction_unlike(mirror, bg, 6), 0.01);
  EXPECT_GT(fraction_different(shaded, mirror, 20), 0.3);
  // the mirror cloth is no longer terracotta
  EXPECT_LT(fraction_dominated_by(mirror, 0, 60), 0.5 * fraction_dominated_by(shaded, 0, 60));
}

TEST(ShadingModes, ShadowDarkensTheFloorUnderTheClothOnly) {
  REQUIRE_XVFB();
  const ViewerRun r = quilt_shots({"4", "O"});
  ASSERT_EQ(r.rc, 0) << describe(r);
  ASSERT_EQ(r.screenshots.size(), 2u) << describe(r);
  const PngImage on = PngImage::load(r.screenshots[0]), off = PngImage::load(r.screenshots[1]);
  long darker = 0, brighter = 0;
  for (int y = 0; y < on.height; ++y)
    for (int x = 0; x < on.width; ++x) {
      const auto a = on.at(x, y), b = off.at(x, y);
      const int d = (a[0] + a[1] + a[2]) - (b[0] + b[1] + b[2]);
      darker += d < -60;
      brighter += d > 60;
    }
  const double pixels = double(on.width) * on.height;
  // the floor below the cloth (the middle of the view) is in shadow; nothing gets lighter
  EXPECT_GT(darker / pixels, 0.05);
  EXPECT_LT(brighter / pixels, 0.001);
  const auto under_on = on.at(on.width / 2, on.height * 5 / 8), under_off = off.at(on.width / 2, on.height * 5 / 8);
  EXPECT_LT(under_on[0] + under_on[1] + under_on[2], (under_off[0] + under_off[1] + under_off[2]) / 2);
  // the floor far from the cloth (the bottom corners) is lit the same either way
  for (int x : {5, on.width - 6}) {
    const auto a = on.at(x, on.height - 6), b = off.at(x, on.height - 6);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], 2) << "x " << x;
  }
}

TEST(ShadingModes, TheSceneKeyPicksTheModeAndKeysOverrideIt) {
  REQUIRE_XVFB();
  // quilt.json says "bump": with no key it looks like pressing 5, not like 3
  const ViewerRun r = quilt_shots({"", "5", "3"});
  ASSERT_EQ(r.rc, 0) << describe(r);
  ASSERT_EQ(r.screenshots.size(), 3u) << describe(r);
  const PngImage scene_look = PngImage::load(r.screenshots[0]), bump = PngImage::load(r.screenshots[1]),
                 shaded = PngImage::load(r.screenshots[2]);
  EXPECT_EQ(fraction_different(scene_look, bump, 0), 0.0);
  EXPECT_GT(fraction_different(scene_look, shaded, 20), 0.03);
}

TEST(ShadingModes, AnUnreadableTextureIsNamedAndTheShippedFabricShown) {
  REQUIRE_XVFB();
  const fs::path dir = fs::path(CLOTHSIM_TEST_OUT_DIR) / "bad_texture_scene";
  fs::create_directories(dir);
  std::ofstream(dir / "broken.png") << "this is not a PNG";
  std::ofstream(dir / "scene.json") << R"({"cloth": {"width": 1, "height": 1, "num_width_points": 20,
      "num_height_points": 20, "pinned": [[0, 0], [19, 0], [0, 19], [19, 19]]},
      "shading": {"mode": "textured", "texture": "broken.png"}})";
  const ViewerRun r = run_clothsim("-f '" + (dir / "scene.json").string() + "' --frames 3 --screenshot shot.png --keys '0:H'");
  ASSERT_EQ(r.rc, 0) << describe(r);
  EXPECT_NE(r.err.find("cannot read texture " + (dir / "broken.png").string()), std::string::npos) << describe(r);
  EXPECT_NE(r.err.find("showing the shipped fabric"), std::string::npos) << describe(r);
  const PngImage img = PngImage::load(r.dir / "shot.png");
  EXPECT_GT(fraction_yellow(img), 0.01);
  EXPECT_GT(fraction_navy(img), 0.01);
}

TEST(ShadingModes, AMissingTextureFileIsASceneError) {
  const fs::path dir = fs::path(CLOTHSIM_TEST_OUT_DIR) / "missing_texture_scene";
  fs::create_directories(dir);
  std::ofstream(dir / "scene.json") << R"({"cloth": {"width": 1, "height": 1, "num_width_points": 4,
      "num_height_points": 4}, "shading": {"texture": "nowhere.png"}})";
  const ViewerRun r = run_clothsim("-f '" + (dir / "scene.json").string() + "' --frames 1", false);
  EXPECT_EQ(r.rc, 2) << describe(r);
  EXPECT_NE(r.err.find("scene.json: shading.texture: cannot find the texture file " + (dir / "nowhere.png").string()),
            std::string::npos)
      << describe(r);
}

TEST(ShadingModes, AMissingShippedTextureIsAnErrorNamingIt) {
  REQUIRE_XVFB();
  // a copy of the binary whose data directory has scene/ and shaders/ but no textures/
  const fs::path install = fs::path(CLOTHSIM_TEST_OUT_DIR) / "install_without_textures";
  fs::remove_all(install);
  fs::create_directories(install);
  const fs::path build = fs::path(CLOTHSIM_BINARY).parent_path();
  fs::copy(CLOTHSIM_BINARY, install / "clothsim");
  fs::copy(build / "scene", install / "scene", fs::copy_options::recursive);
  fs::copy(build / "shaders", install / "shaders", fs::copy_options::recursive);
  const std::string cmd = "LIBGL_ALWAYS_SOFTWARE=1 '" + std::string(CLOTHSIM_XVFB_RUN) +
                          "' -a -s '-screen 0 1280x1024x24' '" + (install / "clothsim").string() +
                          "' --threads 1 --frames 1 > /dev/null 2> '" + (install / "stderr.txt").string() + "'";
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 2);
  const std::string err = read_file(install / "stderr.txt");
  EXPECT_NE(err.find("clothsim: cannot read texture " + (install / "textures" / "fabric_albedo.png").string()),
            std::string::npos)
      << err;
  fs::remove_all(install);
}

// --- capture (docs/capture.md) ---------------------------------------------------------

// A directory holding an `ffmpeg` shell script with `body` (PATH is only this
// directory when clothsim runs, so the script uses shell built-ins only).
fs::path stub_ffmpeg(const std::string& name, const std::string& body) {
  const fs::path dir = fs::path(CLOTHSIM_TEST_OUT_DIR) / ("stub_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "ffmpeg") << "#!/bin/sh\n" << body;
  fs::permissions(dir / "ffmpeg", fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec);
  return dir;
}

std::vector<std::string> lines_of(const fs::path& p) {
  std::vector<std::string> out;
  std::ifstream in(p);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(ViewerCapture, RecordEndsWithAVideoWhenFfmpegIsOnPath) {
  REQUIRE_XVFB();
  // the stub writes its arguments and the frames it found, then the output file (its last argument)
  const fs::path stub = stub_ffmpeg("ok", R"(for a in "$@"; do printf '%s\n' "$a"; done > "${0%/*}/args.txt"
for f in rec/frame_*.png; do printf '%s\n' "$f"; done > "${0%/*}/frames.txt"
for a in "$@"; do out="$a"; done
printf 'video' > "$out"
)");
  const ViewerRun r = run_clothsim("-f '" + scene("plane") + "' --frames 3 --record rec", true, "PATH='" + stub.string() + "'");
  ASSERT_EQ(r.rc, 0) << describe(r);
  const std::vector<std::string> expected = {"-y", "-loglevel", "error", "-framerate", "90", "-start_number", "0",
                                             "-i", "rec/frame_%06d.png", "-vf", "scale=trunc(iw/2)*2:trunc(ih/2)*2",
                                             "-pix_fmt", "yuv420p", "rec/video.mp4"};
  EXPECT_EQ(lines_of(stub / "args.txt"), expected);
  // ffmpeg ran after the last frame was written
  EXPECT_EQ(lines_of(stub / "frames.txt"),
            (std::vector<std::string>{"rec/frame_000000.png", "rec/frame_000001.png", "rec/frame_000002.png"}));
  EXPECT_TRUE(fs::exists(r.dir / "rec" / "video.mp4"));
  EXPECT_NE(r.out.find("clothsim: recording stopped: 3 frames in rec"), std::string::npos) << describe(r);
  EXPECT_NE(r.out.find("clothsim: video saved to rec/video.mp4"), std::string::npos) << describe(r);
}

TEST(ViewerCapture, WithoutFfmpegTheFramesStayPngAndTheViewerSaysSo) {
  REQUIRE_XVFB();
  const ViewerRun r = run_clothsim("-f '" + scene("plane") + "' --frames 2 --record rec", true, "PATH=/nonexistent");
  ASSERT_EQ(r.rc, 0) << describe(r);
  EXPECT_TRUE(fs::exists(r.dir / "rec" / "frame_000001.png"));
  EXPECT_FALSE(fs::exists(r.dir / "rec" / "video.mp4"));
  EXPECT_NE(r.out.find("clothsim: ffmpeg is not on PATH: no video; the frames stay as PNG in rec"), std::string::npos)
      << describe(r);
}

TEST(ViewerCapture, AFailingFfmpegIsReportedWithItsLog) {
  REQUIRE_XVFB();
  const fs::path stub = stub_ffmpeg("fail", "echo 'Unknown encoder' >&2\nexit 1\n");
  const ViewerRun r = run_clothsim("-f '" + scene("plane") + "' --frames 2 --record rec", true, "PATH='" + stub.string() + "'");
  EXPECT_EQ(r.rc, 2) << describe(r);
  EXPECT_NE(r.err.find("clothsim: ffmpeg failed (exit code 1, no video written); see rec/ffmpeg.log"), std::string::npos)
      << describe(r);
  EXPECT_EQ(lines_of(r.dir / "rec" / "ffmpeg.log"), std::vector<std::string>{"Unknown encoder"});
}

TEST(ViewerCapture, TheRecordKeyStartsAndStopsARecording) {
  REQUIRE_XVFB();
  const fs::path stub = stub_ffmpeg("key", "for a in \"$@\"; do out=\"$a\"; done\nprintf 'video' > \"$out\"\n");
  const ViewerRun r =
      run_clothsim("-f '" + scene("plane") + "' --frames 6 --keys '0:H,1:V,4:V'", true, "PATH='" + stub.string() + "'");
  ASSERT_EQ(r.rc, 0) << describe(r);
  std::vector<fs::path> dirs;
  for (const auto& e : fs::directory_iterator(r.dir))
    if (e.path().filename().string().rfind("clothsim-rec-", 0) == 0) dirs.push_back(e.path());
  ASSERT_EQ(dirs.size(), 1u) << describe(r);
  // frames 1, 2 and 3 were shown while recording
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dirs[0])) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"ffmpeg.log", "frame_000000.png", "frame_000001.png",
                                             "frame_000002.png", "video.mp4"}));
  EXPECT_NE(r.out.find("video saved to"), std::string::npos) << describe(r);
}

TEST(ViewerCapture, ViewerObjExportMatchesTheHeadlessOne) {
  REQUIRE_XVFB();
  const ViewerRun r = run_clothsim("-f '" + scene("pinned2") + "' --frames 5 --export-obj obj --every 2");
  ASSERT_EQ(r.rc, 0) << describe(r);
  EXPECT_NE(r.out.find("clothsim: OBJ export stopped: 3 files in obj"), std::string::npos) << describe(r);
  const std::string headless = "cd '" + r.dir.string() + "' && '" + CLOTHSIM_BINARY + "' --headless --threads 1 -f '" +
                               scene("pinned2") + "' --frames 5 --export-obj headless --every 2 > /dev/null 2>&1";
  ASSERT_EQ(std::system(headless.c_str()), 0);
  for (const char* f : {"frame_000000.obj", "frame_000002.obj", "frame_000004.obj"}) {
    ASSERT_TRUE(fs::exists(r.dir / "obj" / f)) << f;
    EXPECT_EQ(read_file(r.dir / "obj" / f), read_file(r.dir / "headless" / f)) << f;
  }
  EXPECT_FALSE(fs::exists(r.dir / "obj" / "frame_000001.obj"));
  EXPECT_FALSE(fs::exists(r.dir / "obj" / "frame_000006.obj"));
}

TEST(ViewerCapture, ViewerPointCachesMatchTheHeadlessOnes) {
  REQUIRE_XVFB();
  const ViewerRun r = run_clothsim("-f '" + scene("pinned2") +
                                   "' --frames 5 --export-pc2 c.pc2 --export-mdd c.mdd --every 2");
  ASSERT_EQ(r.rc, 0) << describe(r);
  EXPECT_NE(r.out.find("clothsim: PC2 cache saved: 3 samples in c.pc2"), std::string::npos) << describe(r);
  EXPECT_NE(r.out.find("clothsim: MDD cache saved: 3 samples in c.mdd"), std::string::npos) << describe(r);
  const std::string headless =
      "cd '" + r.dir.string() + "' && '" + CLOTHSIM_BINARY + "' --headless --threads 1 -f '" +
      scene("pinned2") + "' --frames 5 --export-pc2 h.pc2 --export-mdd h.mdd --every 2 > /dev/null 2>&1";
  ASSERT_EQ(std::system(headless.c_str()), 0);
  EXPECT_EQ(read_file(r.dir / "c.pc2"), read_file(r.dir / "h.pc2"));
  EXPECT_EQ(read_file(r.dir / "c.mdd"), read_file(r.dir / "h.mdd"));
  EXPECT_EQ(read_file(r.dir / "c.pc2").size(), 32u + 3 * 2500 * 12);
}

TEST(ViewerCapture, TheExportKeyStartsAndStopsAnObjSequence) {
  REQUIRE_XVFB();
  // E at frame 1 writes the state then, frames 1 and 2 are simulated, E at frame 3 stops
  const ViewerRun r = run_clothsim("-f '" + scene("pinned2") + "' --frames 5 --keys '0:H,1:E,3:E'");
  ASSERT_EQ(r.rc, 0) << describe(r);
  EXPECT_NE(r.out.find("OBJ export stopped: 3 files in clothsim-obj-"), std::string::npos) << describe(r);
}

TEST(ViewerCapture, ExportIntoANonEmptyDirectoryNeedsForce) {
  REQUIRE_XVFB();
  const ViewerRun first = run_clothsim("-f '" + scene("pinned2") + "' --frames 1 --export-obj '" +
                                       (fs::path(CLOTHSIM_TEST_OUT_DIR) / "export_twice").string() + "' --force");
  ASSERT_EQ(first.rc, 0) << describe(first);
  const ViewerRun r = run_clothsim("-f '" + scene("pinned2") + "' --frames 1 --export-obj '" +
                                   (fs::path(CLOTHSIM_TEST_OUT_DIR) / "export_twice").string() + "'");
  EXPECT_EQ(r.rc, 2) << describe(r);
  EXPECT_NE(r.err.find("export_twice"), std::string::npos) << describe(r);
  EXPECT_NE(r.err.find("--force"), std::string::npos) << describe(r);
}

// --- errors that need no display ---------------------------------------------------------

TEST(ViewerWindow, NoDisplayIsOneLineThatPointsToHeadless) {
  const ViewerRun r = run_clothsim("-f '" + scene("pinned2") + "' --frames 1", /*with_display=*/false);
  EXPECT_EQ(r.rc, 2) << describe(r);
  EXPECT_NE(r.err.find("--headless"), std::string::npos) << describe(r);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << describe(r);
}

TEST(ViewerWindow, BadKeyScriptExitsWith2) {
  const ViewerRun r = run_clothsim("-f '" + scene("pinned2") + "' --frames 1 --keys '3:Q'", false);
  EXPECT_EQ(r.rc, 2) << describe(r);
  EXPECT_NE(r.err.find("unknown key"), std::string::npos) << describe(r);
}

TEST(ViewerWindow, BadMouseScriptExitsWith2) {
  const ViewerRun r = run_clothsim("-f '" + scene("pinned2") + "' --frames 1 --mouse '3:poke:1:2'", false);
  EXPECT_EQ(r.rc, 2) << describe(r);
  EXPECT_NE(r.err.find("--mouse item '3:poke:1:2': unknown action"), std::string::npos) << describe(r);
}

TEST(ViewerWindow, BadSceneExitsWith2BeforeOpeningAWindow) {
  const ViewerRun r = run_clothsim("-f '" + scene("no-such-scene") + "' --frames 1", false);
  EXPECT_EQ(r.rc, 2) << describe(r);
  EXPECT_NE(r.err.find("no-such-scene"), std::string::npos) << describe(r);
}

}  // namespace
