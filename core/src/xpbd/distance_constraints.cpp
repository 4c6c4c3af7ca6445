#include "distance_constraints.h"

#include <algorithm>
#include <cmath>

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

// One spring's projection for the sweeps, the same operations as
// xpbd_distance(): the share of (dx, dy, dz), the spring from b to a, by
// which its ends close in; `live` 0 for a torn spring or one of the other
// colour. Two pinned ends (n = 0) have shares 0 and move nothing.
[[gnu::always_inline]] inline double spring_shift(double dx, double dy, double dz, double n, double gain,
                                                  double rest, double live) {
  const double l = std::sqrt(dx * dx + dy * dy + dz * dz);
  const double g = n * gain / (n * gain + 1.0);
  const double stepped = l - g * (l - rest), limit = 1.1 * rest;
  const double target = stepped < limit ? stepped : limit;
  return l > 0.0 ? live * (l - target) / l : 0.0;
}

// The springs of one colour in slots [begin, end) of a row, whose ends b =
// a - off lie in another row: no mass appears twice, so each spring reads
// and writes its own masses (the loop vectorises).
[[gnu::noinline]] void sweep_across_rows(double* __restrict ax, double* __restrict ay, double* __restrict az,
                                         double* __restrict bx, double* __restrict by, double* __restrict bz,
                                         const double* __restrict wa, const double* __restrict wb,
                                         const double* __restrict rest, const float* __restrict alive,
                                         double gain, int len) {
  for (int q = 0; q < len; ++q) {
    const double n = wa[q] + wb[q];
    const double dx = ax[q] - bx[q], dy = ay[q] - by[q], dz = az[q] - bz[q];
    const double shift = spring_shift(dx, dy, dz, n, gain, rest[q], alive[q]);
    const double share_a = n > 1.5 ? 0.5 : wa[q], share_b = n > 1.5 ? 0.5 : wb[q];
    ax[q] -= share_a * shift * dx, ay[q] -= share_a * shift * dy, az[q] -= share_a * shift * dz;
    bx[q] += share_b * shift * dx, by[q] += share_b * shift * dy, bz[q] += share_b * shift * dz;
  }
}

// The springs of one colour along a row (b = a - step, step 1 or 2): first
// every slot's moves of its two ends from the row as it is (zero for the
// other colour), then each mass takes the move of the one spring of this
// colour it is an end of: move_a[m] from slot m, move_b[m + step] from slot m + step.
template <int step>
[[gnu::noinline]] void sweep_along_row(double* __restrict x, double* __restrict y, double* __restrict z,
                                       const double* __restrict w, const double* __restrict rest,
                                       const float* __restrict alive, double gain, int width, int colour,
                                       double* __restrict max, double* __restrict may, double* __restrict maz,
                                       double* __restrict mbx, double* __restrict mby,
                                       double* __restrict mbz) {
  for (int q = 0; q < step; ++q) max[q] = may[q] = maz[q] = 0.0;
  for (int q = width; q < width + step; ++q) mbx[q] = mby[q] = mbz[q] = 0.0;
  for (int a = step; a < width; ++a) {
    const int b = a - step;
    const double n = w[a] + w[b];
    const double dx = x[a] - x[b], dy = y[a] - y[b], dz = z[a] - z[b];
    const double mine = ((a / step) & 1) == colour;
    const double shift = spring_shift(dx, dy, dz, n, gain, rest[a], mine * alive[a]);
    const double share_a = n > 1.5 ? 0.5 : w[a], share_b = n > 1.5 ? 0.5 : w[b];
    max[a] = -share_a * shift * dx, may[a] = -share_a * shift * dy, maz[a] = -share_a * shift * dz;
    mbx[a] = share_b * shift * dx, mby[a] = share_b * shift * dy, mbz[a] = share_b * shift * dz;
  }
  for (int m = 0; m < width; ++m) {
    x[m] += max[m] + mbx[m + step];
    y[m] += may[m] + mby[m + step];
    z[m] += maz[m] + mbz[m + step];
  }
}

}  // namespace

void make_tethers(const ClothModel& model, XpbdWorkspace& ws) {
  ws.tethered_pins = model.pinned;
  std::vector<int> pins;
  for (int i = 0; i < model.particle_count; ++i)
    if (model.pinned[i]) pins.push_back(i);
  ws.tether_start.assign(model.particle_count + 1, 0);
  ws.tether_pin.clear();
  ws.tether_length.clear();
  std::vector<std::pair<double, int>> nearest;
  for (int i = 0; i < model.particle_count; ++i) {
    ws.tether_start[i] = static_cast<int>(ws.tether_pin.size());
    if (model.pinned[i]) continue;
    nearest.clear();
    for (int p : pins) nearest.push_back({(model.rest_position[i] - model.rest_position[p]).norm(), p});
    const std::size_t keep = std::min<std::size_t>(nearest.size(), tether_pins_per_mass);
    std::partial_sort(nearest.begin(), nearest.begin() + keep, nearest.end());
    for (std::size_t k = 0; k < keep; ++k) {
      ws.tether_pin.push_back(nearest[k].second);
      ws.tether_length.push_back(1.1 * nearest[k].first);
    }
  }
  ws.tether_start[model.particle_count] = static_cast<int>(ws.tether_pin.size());
}

void pull_tethers(ClothState& state, const XpbdWorkspace& ws, int begin, int end) {
  for (int i = begin; i < end; ++i) {
    for (int k = ws.tether_start[i]; k < ws.tether_start[i + 1]; ++k) {
      const Vec3 pin = state.get(ws.tether_pin[k]), p = state.get(i);
      const Vec3 d = p - pin;
      const double len2 = d.squaredNorm(), limit = ws.tether_length[k];
      if (len2 <= limit * limit) continue;
      state.set(i, pin + (limit / std::sqrt(len2)) * d);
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

void sweep_family_colour(const ClothModel& model, const ConstraintGains& gains, ClothState& state, int family,
                         int colour, int row_begin, int row_end, double* scratch) {
  const SpringFamily& fam = model.spring_families[family];
  const int width = model.num_width_points;
  const double* w = model.free_weight.data();
  const double* rest = fam.rest_length.data();
  const float* alive = state.spring_alive[family].data();
  double *x = state.position[0].data(), *y = state.position[1].data(), *z = state.position[2].data();
  // a disabled family keeps only the limit: no compliant step (gain 0)
  const double gain = gains.compliant[family] ? gains.gain : 0.0;
  if (fam.dy == 0) {
    for (int row = row_begin; row < row_end; ++row) {
      const int start = row * width;
      // move_a's three rows, then move_b's, each with room past the row's end
      double* m[6];
      for (int k = 0; k < 6; ++k) m[k] = scratch + k * (width + 2);
      if (std::abs(fam.dx) == 1)
        sweep_along_row<1>(x + start, y + start, z + start, w + start, rest + start, alive + start, gain,
                           width, colour, m[0], m[1], m[2], m[3], m[4], m[5]);
      else
        sweep_along_row<2>(x + start, y + start, z + start, w + start, rest + start, alive + start, gain,
                           width, colour, m[0], m[1], m[2], m[3], m[4], m[5]);
    }
    return;
  }
  // colour: the parity of the row counted in steps of |dy|
  const int dy = std::abs(fam.dy);
  const int x_begin = std::max(0, -fam.dx), x_end = width - std::max(0, fam.dx);
  for (int row = row_begin; row < row_end; ++row) {
    if (((row / dy) & 1) != colour) continue;
    const int a = row * width + x_begin;
    const std::ptrdiff_t b = a - fam.offset;
    sweep_across_rows(x + a, y + a, z + a, x + b, y + b, z + b, w + a, w + b, rest + a, alive + a, gain,
                      x_end - x_begin);
  }
}

void sweep_all_families(const ClothModel& model, const ConstraintGains& gains, ClothState& state,
                        double* scratch) {
  for (int f = 0; f < spring_family_count; ++f) {
    const RowSpan rows = family_rows(model, f);
    for (int colour = 0; colour < 2; ++colour)
      sweep_family_colour(model, gains, state, f, colour, rows.begin, rows.end, scratch);
  }
}

}  // namespace xpbd
CLOTHSIM_SIMD_END
