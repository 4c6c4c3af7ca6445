#include "distance_constraints.h"

#include <algorithm>
#include <cmath>
#include <limits>

// xpbd_distance() (xpbd.h) is no kernel: once, in the baseline target's
// copy of this file (simd_target.h), in namespace clothsim itself.
#if defined(CLOTHSIM_SIMD_BASELINE)
namespace clothsim {

void xpbd_distance(Vec3& pa, Vec3& pb, double wa, double wb, double rest_length, double gain,
                   bool compliant) {
  const double n = wa + wb;
  if (n == 0.0) return;
  const Vec3 d = pa - pb;
  const double len = d.norm();
  if (len == 0.0) return;
  // XPBD with lambda starting at 0 (one pass a substep): the length moves
  // n gain / (n gain + 1) of the way to rest; then at most 1.1 rest (Provot's limit, hard)
  const double k = compliant ? gain : 0.0;
  const double g = n * k / (n * k + 1.0);
  const double target = std::min(len - g * (len - rest_length), 1.1 * rest_length);
  const double shift = (len - target) / len;
  pa -= (wa / n) * shift * d;
  pb += (wb / n) * shift * d;
}

}  // namespace clothsim
#endif

CLOTHSIM_SIMD_BEGIN
namespace xpbd {
namespace {

// The XPBD step's share of the way to rest for a spring whose ends' free
// weights sum to n (0, 1 or 2), as xpbd_distance() computes it:
// n gain / (n gain + 1). Taken from two constants, so no spring divides for it.
struct StepShares {
  double one, two;
};
inline StepShares step_shares(double gain) { return {gain / (gain + 1.0), 2.0 * gain / (2.0 * gain + 1.0)}; }

// One spring's projection for the sweeps, the same operations as
// xpbd_distance(): the share of (dx, dy, dz), the spring from b to a, by
// which its ends close in; `live` 0 for a torn spring. Two pinned ends
// (n = 0) have shares 0 and move nothing.
[[gnu::always_inline]] inline double spring_shift(double dx, double dy, double dz, double n,
                                                  StepShares shares, double rest, double live) {
  const double l = std::sqrt(dx * dx + dy * dy + dz * dz);
  const double g = n > 1.5 ? shares.two : shares.one;
  const double stepped = l - g * (l - rest), limit = 1.1 * rest;
  const double target = stepped < limit ? stepped : limit;
  return l > 0.0 ? live * (l - target) / l : 0.0;
}

// One spring's projection, its ends a and b moved along it by their shares
// (half each, or all to a free end whose other end is pinned).
[[gnu::always_inline]] inline void project_spring(double& ax, double& ay, double& az, double& bx, double& by,
                                                  double& bz, double wa, double wb, double rest, double live,
                                                  StepShares shares) {
  const double n = wa + wb;
  const double dx = ax - bx, dy = ay - by, dz = az - bz;
  const double shift = spring_shift(dx, dy, dz, n, shares, rest, live);
  const double share_a = n > 1.5 ? 0.5 : wa, share_b = n > 1.5 ? 0.5 : wb;
  ax -= share_a * shift * dx, ay -= share_a * shift * dy, az -= share_a * shift * dz;
  bx += share_b * shift * dx, by += share_b * shift * dy, bz += share_b * shift * dz;
}

// How far past their limits springs [0, len) are, for a limit-only sweep
// (gain 0): 0 where every one's squared length is below 0.99999 of its
// squared limit, so the projection would move nothing (each length is
// within its limit) and leaving them gives the bits of projecting them; 2
// where one is more than 1% past; else 1. A cheap pass: no square root,
// no division.
[[gnu::noinline]] int past_limit(const double* __restrict ax, const double* __restrict ay,
                                 const double* __restrict az, const double* __restrict bx,
                                 const double* __restrict by, const double* __restrict bz,
                                 const float* __restrict limit_squared, int len) {
  int over = 0, far = 0;
  for (int q = 0; q < len; ++q) {
    const double dx = ax[q] - bx[q], dy = ay[q] - by[q], dz = az[q] - bz[q];
    const double l2 = dx * dx + dy * dy + dz * dz;
    over += !(l2 < 0.99999 * limit_squared[q]);
    far += !(l2 <= 1.01 * 1.01 * limit_squared[q]);
  }
  return far > 0 ? 2 : over > 0 ? 1 : 0;
}

// The springs of one colour in slots [begin, end) of a row, whose ends b =
// a - off lie in another row: no mass appears twice, so each spring reads
// and writes its own masses (the loop vectorises).
[[gnu::noinline]] void sweep_across_rows(double* __restrict ax, double* __restrict ay, double* __restrict az,
                                         double* __restrict bx, double* __restrict by, double* __restrict bz,
                                         const double* __restrict wa, const double* __restrict wb,
                                         const double* __restrict rest, const float* __restrict alive,
                                         StepShares shares, int len) {
  for (int q = 0; q < len; ++q)
    project_spring(ax[q], ay[q], az[q], bx[q], by[q], bz[q], wa[q], wb[q], rest[q], alive[q], shares);
}

// The springs of one colour along rows (b = a - step, step 1 or 2) with
// both ends in slots [begin, end), in place. Slot a's spring is this
// colour's where (a / step) is odd for colour 1, even for colour 0,
// counting slots over the whole cloth rather than within its row, so a
// sweep of many short rows is one long loop. The colour's springs are the
// runs of `step` slots every 2 step slots, and each mass is an end of one
// of them at most: any order of them gives the plain loop's bits. A slot
// at a row's start has no spring (alive 0) and moves nothing.
template <int step>
[[gnu::noinline]] void sweep_along_rows(double* __restrict x, double* __restrict y, double* __restrict z,
                                        const double* __restrict w, const double* __restrict rest,
                                        const float* __restrict alive, StepShares shares, int begin, int end,
                                        int colour) {
  // blocks of 2 step masses, the first `step` the b ends of the colour's
  // run of `step` springs and the last `step` their a ends; a block's
  // springs in one iteration, so the loop reads each mass once
  const int period = 2 * step, phase = (colour + 1) * step % period;  // a block's start % period
  int block = begin + ((phase - begin) % period + period) % period;
  // a block begun before `begin`: its springs whose b ends lie in [begin, end)
  for (int a = std::max(block - step, begin + step); a < std::min(block, end); ++a) {
    const int b = a - step;
    project_spring(x[a], y[a], z[a], x[b], y[b], z[b], w[a], w[b], rest[a], alive[a], shares);
  }
  for (; block + period <= end; block += period)
    for (int j = 0; j < step; ++j) {
      const int a = block + step + j, b = block + j;
      project_spring(x[a], y[a], z[a], x[b], y[b], z[b], w[a], w[b], rest[a], alive[a], shares);
    }
  for (int a = block + step; a < end; ++a) {  // a block cut short by the end
    const int b = a - step;
    project_spring(x[a], y[a], z[a], x[b], y[b], z[b], w[a], w[b], rest[a], alive[a], shares);
  }
}

// One colour of a family along rows over slots [begin, end).
void sweep_along(int step, double* x, double* y, double* z, const double* w, const double* rest,
                 const float* alive, StepShares shares, int begin, int end, int colour) {
  if (step == 1)
    sweep_along_rows<1>(x, y, z, w, rest, alive, shares, begin, end, colour);
  else
    sweep_along_rows<2>(x, y, z, w, rest, alive, shares, begin, end, colour);
}

}  // namespace

void make_tethers(const ClothModel& model, XpbdWorkspace& ws) {
  const int n = model.particle_count;
  ws.tethered_pins = model.pinned;
  std::vector<int> pins;
  for (int i = 0; i < n; ++i)
    if (model.pinned[i]) pins.push_back(i);
  ws.tether_count = static_cast<int>(std::min<std::size_t>(pins.size(), tether_pins_per_mass));
  const std::size_t slots = static_cast<std::size_t>(ws.tether_count) * n;
  // a pinned mass is its own pin, at no limit
  ws.tether_pin.resize(slots);
  ws.tether_length.assign(slots, std::numeric_limits<double>::infinity());
  for (int k = 0; k < ws.tether_count; ++k)
    for (int i = 0; i < n; ++i) ws.tether_pin[static_cast<std::size_t>(k) * n + i] = i;
  std::vector<std::pair<double, int>> nearest;
  for (int i = 0; i < n; ++i) {
    if (model.pinned[i]) continue;
    nearest.clear();
    for (int p : pins) nearest.push_back({(model.rest_position[i] - model.rest_position[p]).norm(), p});
    std::partial_sort(nearest.begin(), nearest.begin() + ws.tether_count, nearest.end());
    for (int k = 0; k < ws.tether_count; ++k) {
      ws.tether_pin[static_cast<std::size_t>(k) * n + i] = nearest[k].second;
      ws.tether_length[static_cast<std::size_t>(k) * n + i] = 1.1 * nearest[k].first;
    }
  }
}

void pull_tethers(ClothState& state, const XpbdWorkspace& ws, int begin, int end) {
  const std::size_t n = state.position[0].size();
  double* __restrict x = state.position[0].data();
  double* __restrict y = state.position[1].data();
  double* __restrict z = state.position[2].data();
  // tether k of every mass, then k + 1: each mass meets its pins in the
  // same order as one mass at a time would
  for (int k = 0; k < ws.tether_count; ++k) {
    const int* __restrict pin = ws.tether_pin.data() + k * n;
    const double* __restrict limit = ws.tether_length.data() + k * n;
    for (int i = begin; i < end; ++i) {
      const double px = x[pin[i]], py = y[pin[i]], pz = z[pin[i]];
      const double dx = x[i] - px, dy = y[i] - py, dz = z[i] - pz;
      const double len2 = dx * dx + dy * dy + dz * dz;
      if (len2 <= limit[i] * limit[i]) continue;
      const double s = limit[i] / std::sqrt(len2);
      x[i] = px + s * dx, y[i] = py + s * dy, z[i] = pz + s * dz;
    }
  }
}

ConstraintGains constraint_gains(const ClothModel& model, const SimParams& params) {
  ConstraintGains g;
  const double h = params.dt();
  g.gain = params.ks * h * h / model.point_mass(params);
  for (int f = 0; f < spring_family_count; ++f)
    g.compliant[f] = params.spring_type_enabled(static_cast<int>(model.spring_families[f].type));
  return g;
}

RowSpan family_rows(const ClothModel& model, int family) {
  const SpringFamily& fam = model.spring_families[family];
  return {std::abs(fam.dy), model.num_height_points};
}

int sweep_block_count(const ClothModel& model) {
  int blocks = 1;
  while (blocks < 16 && 2 * blocks * sweep_block_min_rows <= model.num_height_points) blocks *= 2;
  return blocks;
}

namespace {
// the first row of block k's band with block k - 1 (k in 1 .. count - 1)
int block_boundary(const ClothModel& model, int k) {
  return static_cast<int>(static_cast<long>(k) * model.num_height_points / sweep_block_count(model));
}
}  // namespace

RowSpan sweep_block(const ClothModel& model, int block) {
  const int last = sweep_block_count(model) - 1;
  return {block == 0 ? 0 : block_boundary(model, block) + 1,
          block == last ? model.num_height_points : block_boundary(model, block + 1) - 1};
}

RowSpan sweep_band(const ClothModel& model, int band) {
  const int boundary = block_boundary(model, band + 1);
  return {boundary - 1, boundary + 1};
}

int sweep_rows(const ClothModel& model, const ConstraintGains& gains, ClothState& state, RowSpan rows,
               RowTouches* touches) {
  int far_past = 0;
  for (int f = 0; f < spring_family_count; ++f) {
    const RowSpan span = family_rows(model, f);
    const int begin = std::max(rows.begin, span.begin), end = std::min(rows.end, span.end);
    if (begin >= end) continue;
    for (int colour = 0; colour < 2; ++colour)
      far_past += sweep_family_colour(model, gains, state, f, colour, begin, end, touches);
  }
  return far_past;
}

int sweep_family_colour(const ClothModel& model, const ConstraintGains& gains, ClothState& state, int family,
                        int colour, int row_begin, int row_end, RowTouches* touches) {
  const SpringFamily& fam = model.spring_families[family];
  const int width = model.num_width_points;
  const double* w = model.free_weight.data();
  const double* rest = fam.rest_length.data();
  const float* alive = state.spring_alive[family].data();
  const float* limit_squared = fam.provot_limit_squared.data();
  double *x = state.position[0].data(), *y = state.position[1].data(), *z = state.position[2].data();
  // a disabled family keeps only the limit: no compliant step (gain 0),
  // and a row whose springs are all well within it stays as it is
  const bool limit_only = !gains.compliant[family] || gains.gain == 0.0;
  const StepShares shares = step_shares(gains.compliant[family] ? gains.gain : 0.0);
  // whether a row's springs, from `row` to `row - dy`, may have moved since
  // the last sweep checked them; and their rows marked moved
  RowTouches* const marks = limit_only ? touches : nullptr;
  const auto may_have_moved = [&](int row, int other) {
    return marks == nullptr || marks->first || marks->touched_at[row] + 1 >= marks->sweep ||
           marks->touched_at[other] + 1 >= marks->sweep;
  };
  const auto mark = [&](int row, int other) {
    if (marks != nullptr) marks->touched_at[row] = marks->touched_at[other] = marks->sweep;
  };
  int far_past = 0;
  if (fam.dy == 0) {
    const int step = std::abs(fam.dx);
    if (!limit_only) {  // the thread's rows in one loop
      sweep_along(step, x, y, z, w, rest, alive, shares, row_begin * width, row_end * width, colour);
      return 0;
    }
    for (int row = row_begin; row < row_end; ++row) {
      const int a = row * width + step, b = row * width;
      if (!may_have_moved(row, row)) continue;
      const int past = past_limit(x + a, y + a, z + a, x + b, y + b, z + b, limit_squared + a, width - step);
      if (past == 0) continue;
      far_past += past == 2;
      mark(row, row);
      sweep_along(step, x, y, z, w, rest, alive, shares, b, b + width, colour);
    }
    return far_past;
  }
  // colour: the parity of the row counted in steps of |dy|
  const int dy = std::abs(fam.dy);
  const int x_begin = std::max(0, -fam.dx), x_end = width - std::max(0, fam.dx);
  for (int row = row_begin; row < row_end; ++row) {
    if (((row / dy) & 1) != colour) continue;
    const int a = row * width + x_begin;
    const std::ptrdiff_t b = a - fam.offset;
    const int len = x_end - x_begin;
    if (limit_only) {
      if (!may_have_moved(row, row - dy)) continue;
      const int past = past_limit(x + a, y + a, z + a, x + b, y + b, z + b, limit_squared + a, len);
      if (past == 0) continue;
      far_past += past == 2;
      mark(row, row - dy);
    }
    sweep_across_rows(x + a, y + a, z + a, x + b, y + b, z + b, w + a, w + b, rest + a, alive + a, shares,
                      len);
  }
  return far_past;
}

}  // namespace xpbd
CLOTHSIM_SIMD_END
