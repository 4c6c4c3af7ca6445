// libFuzzer target over the scene loader: any bytes either parse into a scene
// that satisfies every documented limit, or throw SceneError with the
// "FILE: JSON_PATH: MESSAGE" shape. Anything else (another exception, a
// crash, a sanitizer report, a leak) is a bug. Small scenes that parse are
// also built and stepped a little, so what the loader lets through is
// something the stepper can take.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <string>
#include <string_view>

#include "clothsim/cloth_metrics.h"
#include "clothsim/cloth_model.h"
#include "clothsim/errors.h"
#include "clothsim/scene.h"
#include "clothsim/step.h"

namespace {

constexpr const char* source = "fuzz.json";

[[noreturn]] void bug(const char* what) {
  std::fprintf(stderr, "scene_fuzzer: invariant broken: %s\n", what);
  std::abort();
}

void require(bool ok, const char* what) {
  if (!ok) bug(what);
}

bool finite(const clothsim::Vec3& v) { return v.allFinite(); }

// What the loader promises about a scene it accepted (docs/scene-format.md, docs/errors.md).
void check_scene(const clothsim::Scene& s) {
  const clothsim::ClothSpec& c = s.cloth;
  require(std::isfinite(c.width) && c.width > 0, "cloth.width > 0");
  require(std::isfinite(c.height) && c.height > 0, "cloth.height > 0");
  require(c.num_width_points >= 1 && c.num_height_points >= 1, "point counts >= 1");
  require(clothsim::estimated_memory_bytes(double(c.num_width_points) * c.num_height_points) <=
              clothsim::max_scene_memory_bytes,
          "memory estimate within the limit");
  require(std::isfinite(c.thickness) && c.thickness >= 0, "thickness >= 0");
  for (const auto& [x, y] : c.pinned)
    require(x >= 0 && x < c.num_width_points && y >= 0 && y < c.num_height_points, "pins inside the grid");
  for (const clothsim::Sphere& sp : s.colliders.spheres) {
    require(finite(sp.origin), "sphere origin finite");
    require(std::isfinite(sp.radius) && sp.radius > 0, "sphere radius > 0");
    require(sp.friction >= 0 && sp.friction <= 1, "sphere friction in [0, 1]");
  }
  for (const clothsim::Plane& pl : s.colliders.planes) {
    require(finite(pl.point), "plane point finite");
    require(finite(pl.normal) && std::abs(pl.normal.norm() - 1.0) < 1e-9, "plane normal of unit length");
    require(pl.friction >= 0 && pl.friction <= 1, "plane friction in [0, 1]");
  }
  try {
    s.params.validate();  // the loader must not accept what the parameters reject
  } catch (const clothsim::ParamError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    bug("a loaded scene fails SimParams::validate()");
  }
}

// Builds and steps small scenes: the model must match the spec, and the
// stepper must either stay finite or say it is unstable, never crash.
void exercise(const clothsim::Scene& s) {
  const clothsim::ClothSpec& c = s.cloth;
  if (double(c.num_width_points) * c.num_height_points > 400) return;  // keep executions fast
  clothsim::ClothModel model;
  try {
    model = clothsim::build_cloth_model(c);
  } catch (const clothsim::ParamError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    bug("a loaded scene fails build_cloth_model()");
  }
  require(model.particle_count == c.num_width_points * c.num_height_points, "particle count = n * m");
  for (const auto& [x, y] : c.pinned) require(model.pinned[model.index(x, y)] == 1, "pinned flag set");
  clothsim::ClothState state = model.initial_state();
  require(clothsim::all_finite(state), "initial state finite");
  clothsim::StepWorkspace ws(model);
  clothsim::SimParams params = s.params;
  for (int k = 0; k < 3; ++k) {
    clothsim::step(model, s.colliders, params, state, ws, {.threads = 1});
    if (clothsim::check_stability(model, state).unstable) break;
  }
  (void)clothsim::max_stretch(model, state);
  (void)clothsim::kinetic_energy(model, params, state);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const clothsim::Scene scene = clothsim::parse_scene(text, source);
    check_scene(scene);
    exercise(scene);
  } catch (const clothsim::SceneError& e) {
    const std::string what = e.what();
    require(what.rfind(std::string(source) + ": ", 0) == 0, "SceneError starts with 'FILE: '");
    require(e.file() == source, "SceneError::file() is the source");
    require(!e.message().empty(), "SceneError has a message");
    require(what.find('\n') == std::string::npos, "SceneError is one line");
  }
  // Any other exception escapes and libFuzzer reports it as a crash.
  return 0;
}
