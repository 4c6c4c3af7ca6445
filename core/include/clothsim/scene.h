#pragma once
// Scene files: the plain description parsed from JSON, then built into a
// model, colliders and parameters. The format is in docs/scene-format.md.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "clothsim/cloth_model.h"
#include "clothsim/colliders.h"
#include "clothsim/shading.h"
#include "clothsim/sim_params.h"

namespace clothsim {

struct Scene {
  std::string source;  // file name (or a label) used in error messages
  ClothSpec cloth;
  SimParams params;
  Colliders colliders;
  ShadingSpec shading;  // how the viewer draws it (the "shading" key)
  bool sets_simulation_steps = false;  // the file gives simulation_steps (else the solver's default)
};

// Switches the scene to `solver` (the --solver flag, the panel): where the
// file gives no simulation_steps, the steps per frame become that solver's default.
void use_solver(Scene& scene, Solver solver);

// Grids whose estimated memory exceeds this are refused (bytes).
inline constexpr double max_scene_memory_bytes = 2.0 * 1024 * 1024 * 1024;
// Estimated bytes of model + state + workspace for a grid of `particles` masses.
double estimated_memory_bytes(double particles);

// The largest scene file load_scene reads: a hand-written scene is a few
// kilobytes, and parsing JSON takes several times its size in memory.
inline constexpr std::uintmax_t max_scene_file_bytes = std::uintmax_t{64} << 20;

// Reads and validates a scene file. Throws SceneError naming the file, the JSON
// path and what was expected; at once for a directory, a file that is not a
// regular file (/dev/zero, a FIFO) or one over max_scene_file_bytes.
Scene load_scene(const std::filesystem::path& path);
// The same from text; `source` names it in errors.
Scene parse_scene(std::string_view json_text, const std::string& source);

}  // namespace clothsim
