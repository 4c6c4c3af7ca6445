// Steps a scene for whole simulated seconds and prints every mass's position,
// full precision, one per line: built natively and to WebAssembly (run under
// node), so scripts/test-web.sh can compare the two cores number by number.
//   clothsim-position-dump SCENE.json [SECONDS] [verlet|xpbd]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "clothsim/errors.h"
#include "clothsim/scene.h"
#include "clothsim/simulation.h"

int main(int argc, char** argv) {
  if (argc < 2 || argc > 4) {
    std::fprintf(stderr, "usage: %s SCENE.json [SECONDS] [verlet|xpbd]\n", argv[0]);
    return 2;
  }
  try {
    clothsim::Scene scene = clothsim::load_scene(argv[1]);
    const long seconds = argc > 2 ? std::strtol(argv[2], nullptr, 10) : 1;
    if (seconds < 1)
      throw clothsim::Error(std::string("SECONDS must be a whole number >= 1, not ") + argv[2]);
    if (argc > 3) {
      const auto solver = clothsim::solver_from_name(argv[3]);
      if (!solver) throw clothsim::Error(std::string("the solver must be verlet or xpbd, not ") + argv[3]);
      clothsim::use_solver(scene, *solver);
    }
    clothsim::Simulation sim(std::move(scene), 1);
    const clothsim::Instability u = sim.run(seconds * sim.params().frames_per_sec);
    if (u.unstable) throw clothsim::Error("the simulation became unstable: " + u.reason);
    const clothsim::ClothState& s = sim.state();
    std::printf("masses %d steps %llu time %.17g\n", sim.model().particle_count,
                static_cast<unsigned long long>(s.step_count), s.time);
    for (int i = 0; i < sim.model().particle_count; ++i) {
      const clothsim::Vec3 p = s.get(i);
      std::printf("%.17g %.17g %.17g\n", p.x(), p.y(), p.z());
    }
  } catch (const clothsim::Error& e) {
    std::fprintf(stderr, "clothsim-position-dump: %s\n", e.what());
    return 2;
  }
  return 0;
}
