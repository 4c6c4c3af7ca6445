#include "clothsim/sim_params.h"

#include <cmath>
#include <string>

#include "clothsim/errors.h"

namespace clothsim {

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
  require(gravity.allFinite(), "gravity must be finite");
}

}  // namespace clothsim
