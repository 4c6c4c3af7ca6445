#pragma once
// Tearing (docs/tearing.md): a spring breaks once it is longer than
// params.tear_stretch x its rest length. ClothState::spring_alive records
// which springs are left; a torn one exerts no force and Provot skips it. The
// drawn and exported mesh keeps only the triangles whose three edges are intact.
#include <cstddef>

#include "clothsim/cloth_model.h"
#include "clothsim/cloth_state.h"
#include "clothsim/sim_params.h"

namespace clothsim {

// Where one spring lives in the families: spring_families[family], slot a.
struct SpringSlot {
  int family = -1;  // -1: no spring joins the two masses
  int slot = -1;
  bool valid() const { return family >= 0; }
};

// The spring joining masses u and v (either order), or an invalid slot.
SpringSlot spring_slot(const ClothModel& model, int u, int v);

// Whether spring k of the flat list (model.spring_a / spring_b) is intact.
bool is_spring_alive(const ClothModel& model, const ClothState& state, std::size_t k);

// Whether a spring whose ends differ by (dx, dy, dz) is past the tear limit:
// the one comparison the step and the reference step both make.
inline bool past_tear_limit(double dx, double dy, double dz, double rest_length, double tear_stretch) {
  const double limit = tear_stretch * rest_length;
  return dx * dx + dy * dy + dz * dz > limit * limit;
}

// The tear stage: clears every intact spring past the limit and adds them to
// state.torn_springs. Returns how many tore; does nothing when tearing is off.
int tear_springs(const ClothModel& model, const SimParams& params, ClothState& state);

// Whether model.triangles[t] still has all its edges (an edge that is no
// spring cannot tear). Torn triangles are left out of normals, OBJ and drawing.
bool triangle_intact(const ClothModel& model, const ClothState& state, std::size_t t);
std::size_t intact_triangle_count(const ClothModel& model, const ClothState& state);

}  // namespace clothsim
