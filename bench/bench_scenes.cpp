#include "bench_scenes.h"

#include <algorithm>

#include "clothsim/stability.h"

namespace clothsim::bench {

Scene seed_scene(const std::string& name) {
  return load_scene(std::filesystem::path(CLOTHSIM_SOURCE_DIR) / "scene" / (name + ".json"));
}

Scene scaled_self_collision(int n) {
  Scene s = seed_scene("selfCollision");
  s.cloth.num_width_points = s.cloth.num_height_points = n;
  s.cloth.thickness = 0.0095 * 50.0 / n;
  return s;
}

Scene within_stability_limit(Scene s, double load) {
  const StabilityEstimate e = estimate_stability(build_cloth_model(s.cloth), s.params);
  s.params.ks = std::min(s.params.ks, ks_for_load(e, s.params, load));
  return s;
}

}  // namespace clothsim::bench
