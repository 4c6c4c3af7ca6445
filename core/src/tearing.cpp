#include "clothsim/tearing.h"

namespace clothsim {
namespace {

// One family over slots [begin, end), b = a - off: alive[a] becomes 0 where the
// spring is past the limit. Branch-free, so it vectorises; returns how many of
// the intact springs tore.
int tear_family(const double* __restrict x, const double* __restrict y, const double* __restrict z,
                std::ptrdiff_t off, const double* __restrict rest, float* __restrict alive, double tear_stretch,
                int begin, int end) {
  int torn = 0;
  for (int a = begin; a < end; ++a) {
    const bool past = past_tear_limit(x[a - off] - x[a], y[a - off] - y[a], z[a - off] - z[a], rest[a], tear_stretch);
    torn += past && alive[a] != 0.0;
    alive[a] = past ? 0.0f : alive[a];
  }
  return torn;
}

}  // namespace

SpringSlot spring_slot(const ClothModel& model, int u, int v) {
  const int a = u > v ? u : v;
  const std::ptrdiff_t offset = static_cast<std::ptrdiff_t>(a) - (u > v ? v : u);
  // Two families can share an offset on narrow grids (structural left and
  // shearing upper-right when 2 wide), but only one of them has a spring at
  // slot a: b = a - offset has one grid position, so one shape reaches it.
  for (int f = 0; f < spring_family_count; ++f) {
    const SpringFamily& fam = model.spring_families[f];
    if (fam.offset == offset && fam.exists[a] != 0.0) return {f, a};
  }
  return {};
}

bool is_spring_alive(const ClothModel& model, const ClothState& state, std::size_t k) {
  const SpringSlot s = spring_slot(model, model.spring_a[k], model.spring_b[k]);
  return state.spring_alive[s.family][s.slot] != 0.0;
}

int tear_springs(const ClothModel& model, const SimParams& params, ClothState& state) {
  if (!params.tearing()) return 0;
  int torn = 0;
  for (int f = 0; f < spring_family_count; ++f) {
    const SpringFamily& fam = model.spring_families[f];
    torn += tear_family(state.position[0].data(), state.position[1].data(), state.position[2].data(), fam.offset,
                        fam.rest_length.data(), state.spring_alive[f].data(), params.tear_stretch,
                        static_cast<int>(fam.offset), model.particle_count);
  }
  state.torn_springs += torn;
  return torn;
}

bool triangle_intact(const ClothModel& model, const ClothState& state, std::size_t t) {
  const auto& tri = model.triangles[t];
  for (int k = 0; k < 3; ++k) {
    const SpringSlot s = spring_slot(model, tri[k], tri[(k + 1) % 3]);
    if (s.valid() && state.spring_alive[s.family][s.slot] == 0.0) return false;
  }
  return true;
}

std::size_t intact_triangle_count(const ClothModel& model, const ClothState& state) {
  std::size_t count = 0;
  for (std::size_t t = 0; t < model.triangles.size(); ++t) count += triangle_intact(model, state, t);
  return count;
}

}  // namespace clothsim
