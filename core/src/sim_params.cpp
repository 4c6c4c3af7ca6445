#include "clothsim/sim_params.h"

#include <cmath>
#include <string>

#include "clothsim/errors.h"
#include "clothsim/xpbd.h"
#include "portable_pow.h"

namespace clothsim {

const char* solver_name(Solver solver) { return solver == Solver::xpbd ? "xpbd" : "verlet"; }

std::optional<Solver> solver_from_name(std::string_view name) {
  if (name == "verlet") return Solver::verlet;
  if (name == "xpbd") return Solver::xpbd;
  return std::nullopt;
}

int default_simulation_steps(Solver solver, const ClothSpec& cloth, int frames_per_sec) {
  return solver == Solver::xpbd ? xpbd_default_substeps(cloth, frames_per_sec) : 30;
}

double SimParams::velocity_kept_per_step() const {
  const double keep = 1.0 - damping / 100.0;
  if (simulation_steps == damping_steps) return keep;
  // the same bits on every processor and in the browser (portable_pow.h)
  return portable_pow(keep, static_cast<double>(damping_steps) / simulation_steps);
}

double SimParams::friction_per_step(double friction) const {
  if (simulation_steps == damping_steps) return friction;
  return 1.0 - portable_pow(1.0 - friction, static_cast<double>(damping_steps) / simulation_steps);
}

bool SimParams::spring_type_enabled(int type) const {
  switch (type) {
    case 0: return enable_structural;
    case 1: return enable_shearing;
    default: return enable_bending;
  }
}

void SimParams::validate() const {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw ParamError(std::string("invalid simulation parameter: ") + what);
  };
  require(std::isfinite(ks) && ks >= 0, "ks must be a finite number >= 0");
  require(std::isfinite(density) && density > 0, "density must be a finite number > 0");
  require(std::isfinite(damping) && damping >= 0 && damping <= 100, "damping must be in [0, 100] percent");
  require(frames_per_sec >= 1, "frames_per_sec must be >= 1");
  require(simulation_steps >= 1, "simulation_steps must be >= 1");
  require(damping_steps >= 1, "damping_steps must be >= 1");
  require(gravity.allFinite(), "gravity must be finite");
  require(wind.direction.allFinite() && std::abs(wind.direction.norm() - 1.0) < 1e-9,
          "wind.direction must be a unit vector");
  require(std::isfinite(wind.speed) && wind.speed >= 0 && wind.speed <= 1000, "wind.speed must be in [0, 1000] m/s");
  require(std::isfinite(wind.turbulence) && wind.turbulence >= 0 && wind.turbulence <= 1,
          "wind.turbulence must be in [0, 1]");
  require(std::isfinite(wind.length_scale) && wind.length_scale > 0, "wind.length_scale must be a finite number > 0");
  require(std::isfinite(wind.time_scale) && wind.time_scale > 0, "wind.time_scale must be a finite number > 0");
  require(std::isfinite(wind.air_density) && wind.air_density >= 0, "wind.air_density must be a finite number >= 0");
  require(std::isfinite(wind.drag_coefficient) && wind.drag_coefficient >= 0 && wind.drag_coefficient <= 10,
          "wind.drag_coefficient must be in [0, 10]");
  require(std::isfinite(wind.lift_coefficient) && wind.lift_coefficient >= 0 && wind.lift_coefficient <= 10,
          "wind.lift_coefficient must be in [0, 10]");
  require(std::isfinite(self_friction) && self_friction >= 0 && self_friction <= 1, "self_friction must be in [0, 1]");
  // <= 1 would tear the cloth at rest
  require(tear_stretch == 0.0 || (std::isfinite(tear_stretch) && tear_stretch > 1.0),
          "tear_stretch must be 0 (no tearing) or a finite number > 1 (x rest length)");
}

}  // namespace clothsim
