// Provot's constraint, family by family (provot.h). Every sweep tests the
// springs with the same formulas in the same order, so all of them give the
// bits of the plain sequential loop.
#include "provot.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "clothsim/step.h"
#include "lanes.h"

CLOTHSIM_SIMD_BEGIN
namespace {

// The positions, written in place by the corrections.
struct Positions {
  double *x, *y, *z;
};

Positions positions_of(ClothState& state) {
  return {state.position[0].data(), state.position[1].data(), state.position[2].data()};
}

// The slots a of [begin, end), at most 64 of them, whose spring may be
// longer than 1.1 rest, as bit a - begin: the length squared above
// provot_limit_squared, (1.1 rest)^2 rounded down, which counts a torn
// spring as intact (a superset of the springs over: the sweep tests those
// one by one with over_limit()).
std::uint64_t may_be_over(const Positions& p, std::ptrdiff_t off, const float* limit_squared, int begin,
                          int end) {
  const double *x = p.x, *y = p.y, *z = p.z;
  std::uint64_t bits = 0;
  int a = begin;
  for (; a + lane_count <= end; a += lane_count) {
    Lanes xa, ya, za, xb, yb, zb;
    load_lanes(xa, x + a), load_lanes(ya, y + a), load_lanes(za, z + a);
    load_lanes(xb, x + a - off), load_lanes(yb, y + a - off), load_lanes(zb, z + a - off);
    FloatLanes limit;
    load_lanes(limit, limit_squared + a);
    const Lanes dx = xb - xa, dy = yb - ya, dz = zb - za;
    const unsigned over = lanes_less(widened(limit), dx * dx + dy * dy + dz * dz, all_lanes);
    bits |= static_cast<std::uint64_t>(over) << (a - begin);
  }
  for (; a < end; ++a) {
    const double dx = x[a - off] - x[a], dy = y[a - off] - y[a], dz = z[a - off] - z[a];
    bits |= static_cast<std::uint64_t>(dx * dx + dy * dy + dz * dz > limit_squared[a]) << (a - begin);
  }
  return bits;
}

// One family's slots as the sweeps read them.
struct FamilyView {
  std::ptrdiff_t off;          // slot a's spring ends at a and b = a - off
  const float* limit_squared;  // provot_limit_squared
  const double* rest;
  const float* alive;  // torn: not held
};

FamilyView view_of(const ClothModel& model, const ClothState& state, int family) {
  const SpringFamily& fam = model.spring_families[family];
  return {fam.offset, fam.provot_limit_squared.data(), fam.rest_length.data(),
          state.spring_alive[family].data()};
}

// Whether the intact spring at slot a is longer than 1.1 rest: provot_correct()'s test.
inline bool over_limit(const Positions& p, const FamilyView& v, int a) {
  const std::ptrdiff_t off = v.off;
  const double dx = p.x[a - off] - p.x[a], dy = p.y[a - off] - p.y[a], dz = p.z[a - off] - p.z[a];
  const double max_len = 1.1 * v.rest[a];
  return v.alive[a] != 0.0 && dx * dx + dy * dy + dz * dz > max_len * max_len;
}

// provot_correct()'s body, inlined into the Provot sweep (a call per correction showed in its profile).
[[gnu::always_inline]] inline void correct_spring(Vec3& pa, bool a_pinned, Vec3& pb, bool b_pinned,
                                                  double rest_length) {
  const double max_len = 1.1 * rest_length;
  const Vec3 ab = pb - pa;
  const double len2 = ab.squaredNorm();
  if (len2 <= max_len * max_len || (a_pinned && b_pinned)) return;
  const double len = std::sqrt(len2);
  const Vec3 excess = ab * ((len - max_len) / len);  // pulls a toward b by this much in total
  if (a_pinned) {
    pb -= excess;
  } else if (b_pinned) {
    pa += excess;
  } else {
    pa += 0.5 * excess;
    pb -= 0.5 * excess;
  }
}

// The spring at slot a, over its limit, corrected in place.
inline void correct_slot(const Positions& p, const std::uint8_t* pinned, const FamilyView& v, int a) {
  const int b = static_cast<int>(a - v.off);
  Vec3 pa(p.x[a], p.y[a], p.z[a]), pb(p.x[b], p.y[b], p.z[b]);
  correct_spring(pa, pinned[a], pb, pinned[b], v.rest[a]);
  p.x[a] = pa.x(), p.y[a] = pa.y(), p.z[a] = pa.z();
  p.x[b] = pb.x(), p.y[b] = pb.y(), p.z[b] = pb.z();
}

// The Provot sweep over one family's slots [begin, end), in order, 64 at a
// time: the slots whose spring may be over (may_be_over(), when the sweep
// reaches them) are tested one by one, lowest first. A correction at slot a
// moves a and b = a - off; of the springs on them only the one at a + off
// (whose end b is a) is still ahead, so it is tested too. A skipped spring
// is under its limit with the positions it has when its turn comes, so
// skipping it changes nothing. Returns the springs it corrected.
int provot_sweep(const ClothModel& model, ClothState& state, int family, int begin, int end) {
  constexpr int chunk = 64;
  const Positions p = positions_of(state);
  const FamilyView v = view_of(model, state, family);
  int corrected = 0;
  for (int c = std::max(begin, static_cast<int>(v.off)); c < end; c += chunk) {
    const int c_end = std::min(c + chunk, end);
    std::uint64_t ahead = may_be_over(p, v.off, v.limit_squared, c, c_end);
    while (ahead != 0) {
      const int a = c + std::countr_zero(ahead);
      ahead &= ahead - 1;
      if (!over_limit(p, v, a)) continue;
      correct_slot(p, model.pinned.data(), v, a);
      ++corrected;
      if (a + v.off < c_end) ahead |= std::uint64_t{1} << (a + v.off - c);
    }
  }
  return corrected;
}

}  // namespace

// Part `part` of `parts` of one family's Provot sweep. A family's springs
// form chains (each spring's end b is the end a of the one before it along
// dx, dy), and a correction moves only masses of its own chain, so chains
// may be swept apart and in any order between them, each in slot order, with
// the same result as the whole family in slot order. A part takes whole
// chains: the rows for a family along rows (dy = 0), else the chains whose
// column at row 0, x - y dx / dy, is in its share; in each row its slots
// are then one run, swept in order.
// Returns the springs it corrected.
int provot_family_part(const ClothModel& model, ClothState& state, int family, int part, int parts) {
  const SpringFamily& fam = model.spring_families[family];
  const int w = model.num_width_points, h = model.num_height_points;
  auto cut = [&](int count, int k) { return static_cast<int>(static_cast<long long>(count) * k / parts); };
  if (fam.dy == 0)
    return provot_sweep(model, state, family, model.index(0, cut(h, part)), model.index(0, cut(h, part + 1)));
  const int slope = fam.dx / fam.dy;  // -1, 0 or 1 (family_shapes): x - y slope is constant along a chain
  const int lowest = -std::max(0, (h - 1) * slope), highest = (w - 1) - std::min(0, (h - 1) * slope);
  const int chains = highest - lowest + 1;
  const int first = lowest + cut(chains, part), past = lowest + cut(chains, part + 1);
  int corrected = 0;
  for (int row = 0; row < h; ++row) {
    const int x0 = std::clamp(first + row * slope, 0, w), x1 = std::clamp(past + row * slope, 0, w);
    if (x0 < x1)
      corrected += provot_sweep(model, state, family, model.index(x0, row), model.index(0, row) + x1);
  }
  return corrected;
}

// Whether provot_family_part() can split every family into chains: each
// family steps 0 or as many columns as rows.
bool provot_splits(const ClothModel& model) {
  for (const SpringFamily& fam : model.spring_families)
    if (fam.dy != 0 && fam.dx % fam.dy != 0) return false;
  return true;
}

// Every intact spring, enabled or not.
int provot_sweep_families(const ClothModel& model, ClothState& state, int first, int last) {
  int corrected = 0;
  for (int f = first; f < last; ++f) corrected += provot_sweep(model, state, f, 0, model.particle_count);
  return corrected;
}

void provot_correct(Vec3& pa, bool a_pinned, Vec3& pb, bool b_pinned, double rest_length) {
  correct_spring(pa, a_pinned, pb, b_pinned, rest_length);
}

int enforce_provot(const ClothModel& model, ClothState& state) {
  return provot_sweep_families(model, state, 0, spring_family_count);
}

CLOTHSIM_SIMD_END
