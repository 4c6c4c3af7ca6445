#include "self_contacts.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace clothsim {

bool xpbd_contact(Vec3& pi, Vec3& pj, const Vec3& pi0, const Vec3& pj0, double wi, double wj, double distance,
                  double friction) {
  const double n_free = wi + wj;
  if (n_free == 0.0) return false;
  const Vec3 d = pi - pj;
  const double len2 = d.squaredNorm();
  if (len2 >= distance * distance || len2 == 0.0) return false;
  const double len = std::sqrt(len2);
  const Vec3 normal = d / len;
  const double push = (distance - len) / n_free;
  pi += wi * push * normal;
  pj -= wj * push * normal;
  // friction: `friction` of the relative sliding over the substep taken away, shared as the push is
  const Vec3 slide = (pi - pi0) - (pj - pj0);
  const Vec3 tangential = slide - slide.dot(normal) * normal;
  pi -= (wi / n_free) * friction * tangential;
  pj += (wj / n_free) * friction * tangential;
  return true;
}

namespace {

XpbdContactRule contact_rule(double width, double height, int nw, int nh, double thickness) {
  const double spacing_x = width / std::max(1, nw - 1), spacing_y = height / std::max(1, nh - 1);
  XpbdContactRule rule;
  rule.distance = std::max(2.0 * thickness, 0.9 * std::min(spacing_x, spacing_y));
  rule.margin = rule.distance;
  rule.max_move = 0.5 * rule.distance;
  return rule;
}

}  // namespace

XpbdContactRule xpbd_contact_rule(const ClothModel& model) {
  return contact_rule(model.width, model.height, model.num_width_points, model.num_height_points, model.thickness);
}

XpbdContactRule xpbd_contact_rule(const ClothSpec& cloth) {
  return contact_rule(cloth.width, cloth.height, cloth.num_width_points, cloth.num_height_points, cloth.thickness);
}

int xpbd_default_substeps(const ClothSpec& cloth, int frames_per_sec) {
  const double per_frame = xpbd_reference_speed / std::max(1, frames_per_sec);  // m
  const double needed = std::ceil(per_frame / xpbd_contact_rule(cloth).max_move);
  // a degenerate cloth (no thickness, one point) has no finite need
  return needed > xpbd_min_substeps && needed < 1000 ? static_cast<int>(needed) : xpbd_min_substeps;
}

namespace xpbd {
namespace {

using Cell = XpbdWorkspace::Cell;

// Clamped to a million cells either way (NaN too), so the conversion is defined.
std::int64_t cell_index(double v, double size) {
  const double c = std::floor(v / size);
  return static_cast<std::int64_t>(c > -1e6 ? std::min(c, 1e6) : -1e6);
}

Cell cell_of(double x, double y, double z, double size) {
  return {cell_index(x, size), cell_index(y, size), cell_index(z, size)};
}

// 21 bits per axis: distinct for every cell within a million cells of the origin.
std::uint64_t pack(const Cell& c) {
  constexpr std::int64_t bias = 1 << 20, mask = (1 << 21) - 1;
  return (static_cast<std::uint64_t>((c.x + bias) & mask) << 42) |
         (static_cast<std::uint64_t>((c.y + bias) & mask) << 21) |
         static_cast<std::uint64_t>((c.z + bias) & mask);
}

std::uint32_t bucket_of(const Cell& c, std::uint32_t mask) {
  const auto h = static_cast<std::uint64_t>(c.x * 92837111) ^ static_cast<std::uint64_t>(c.y * 689287499) ^
                 static_cast<std::uint64_t>(c.z * 283923481);
  return static_cast<std::uint32_t>(h) & mask;
}

}  // namespace

bool neighbours_still_valid(const ClothState& state, const XpbdWorkspace& ws, const XpbdContactRule& rule) {
  if (!ws.built) return false;
  const int n = state.particle_count();
  // two tests, either enough: every mass within margin / 2 of where it was
  // (a cloth held by its pins), or every displacement within a box whose
  // diagonal is the margin (a cloth moving as a whole)
  double farthest2 = 0.0;
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    const Vec3 moved(state.position[0][i] - ws.built_at[0][i], state.position[1][i] - ws.built_at[1][i],
                     state.position[2][i] - ws.built_at[2][i]);
    farthest2 = std::max(farthest2, moved.squaredNorm());
    lo = lo.cwiseMin(moved);
    hi = hi.cwiseMax(moved);
  }
  // NaN compares false: an unusable state rebuilds (and the stepper reports it)
  return 4.0 * farthest2 <= rule.margin * rule.margin || (hi - lo).squaredNorm() <= rule.margin * rule.margin;
}

void sort_into_cells(const ClothModel& model, const ClothState& state, const XpbdContactRule& rule,
                     XpbdWorkspace& ws, int threads) {
  const int n = model.particle_count;
  const double reach = rule.distance + rule.margin;
  const std::uint32_t buckets = std::bit_ceil(static_cast<std::uint32_t>(2 * n));
  const std::uint32_t mask = buckets - 1;
  ws.cell_start.assign(buckets + 1, 0);
  ws.cell_entries.resize(n);
  ws.entry_cell.resize(n);
  ws.mass_cell.resize(n);
  ws.entry_position.resize(n);
  ws.has_neighbours.resize(n);
  for (int axis = 0; axis < 3; ++axis) ws.built_at[axis].resize(n);
  if (ws.thread_pairs.size() < static_cast<std::size_t>(threads)) ws.thread_pairs.resize(threads);
  const double *x = state.position[0].data(), *y = state.position[1].data(), *z = state.position[2].data();
  // counting sort of the masses by bucket: counts, their running sums (each
  // bucket's end), then each mass placed just below its bucket's end, which
  // leaves cell_start[b] at bucket b's start
  for (int i = 0; i < n; ++i) {
    ws.mass_cell[i] = cell_of(x[i], y[i], z[i], reach);
    ++ws.cell_start[bucket_of(ws.mass_cell[i], mask)];
  }
  for (std::uint32_t b = 1; b <= buckets; ++b) ws.cell_start[b] += ws.cell_start[b - 1];
  for (int i = n - 1; i >= 0; --i) {
    const std::uint32_t slot = --ws.cell_start[bucket_of(ws.mass_cell[i], mask)];
    ws.cell_entries[slot] = i;
    ws.entry_cell[slot] = pack(ws.mass_cell[i]);
    ws.entry_position[slot] = {x[i], y[i], z[i]};
  }
}

void find_pairs(const ClothModel& model, const ClothState& state, const XpbdContactRule& rule, XpbdWorkspace& ws,
                int thread, int begin, int end) {
  const double reach = rule.distance + rule.margin, reach2 = reach * reach;
  const std::uint32_t mask = static_cast<std::uint32_t>(ws.cell_start.size() - 2);
  const int width = model.num_width_points;
  const double *x = state.position[0].data(), *y = state.position[1].data(), *z = state.position[2].data();
  std::vector<std::uint64_t>& out = ws.thread_pairs[thread];
  out.clear();
  // each mass against its own cell's later masses (by index) and every mass
  // of the 13 cells of the forward half of its 3 x 3 x 3 block: each pair once
  for (int i = begin; i < end; ++i) {
    const Cell c = ws.mass_cell[i];
    const double xi = x[i], yi = y[i], zi = z[i];
    for (int k = 0; k < 14; ++k) {
      // cell 13 of the block is its centre; 14 .. 26 the forward half
      const int m = 13 + k;
      const Cell nc{c.x + m % 3 - 1, c.y + m / 3 % 3 - 1, c.z + m / 9 - 1};
      const std::uint64_t key = pack(nc);
      const std::uint32_t b = bucket_of(nc, mask);
      for (std::uint32_t e = ws.cell_start[b]; e < ws.cell_start[b + 1]; ++e) {
        // the entry's own copy of the position: a bucket's masses read in a row
        const auto& q = ws.entry_position[e];
        const double dx = xi - q[0], dy = yi - q[1], dz = zi - q[2];
        if (dx * dx + dy * dy + dz * dz >= reach2 || ws.entry_cell[e] != key) continue;
        const int j = static_cast<int>(ws.cell_entries[e]);
        if (k == 0 && j <= i) continue;
        // grid neighbours (one row or column apart) are held by their springs
        if (std::abs(i % width - j % width) <= 1 && std::abs(i / width - j / width) <= 1) continue;
        const int lo = std::min(i, j), hi = std::max(i, j);
        out.push_back(static_cast<std::uint64_t>(lo) << 32 | static_cast<std::uint32_t>(hi));
      }
    }
    for (int axis = 0; axis < 3; ++axis) ws.built_at[axis][i] = state.position[axis][i];
  }
}

void gather_pairs(XpbdWorkspace& ws, int threads) {
  const std::size_t n = ws.has_neighbours.size();
  std::size_t total = 0;
  for (int t = 0; t < threads; ++t) total += ws.thread_pairs[t].size();
  ws.pair_i.resize(total);
  ws.pair_j.resize(total);
  ws.pair_distance.resize(total);
  // a counting sort by i: each i's pairs counted, the running sums (where
  // each i's pairs end), then each pair placed just below its i's end,
  // which leaves pair_start[i] at i's first pair
  ws.pair_start.assign(n + 1, 0);
  for (int t = 0; t < threads; ++t)
    for (std::uint64_t key : ws.thread_pairs[t]) ++ws.pair_start[(key >> 32) + 1];
  for (std::size_t i = 1; i <= n; ++i) ws.pair_start[i] += ws.pair_start[i - 1];
  std::fill(ws.has_neighbours.begin(), ws.has_neighbours.end(), 0);
  ws.pair_fill.assign(ws.pair_start.begin(), ws.pair_start.end() - 1);
  for (int t = 0; t < threads; ++t)
    for (std::uint64_t key : ws.thread_pairs[t]) {
      const auto i = static_cast<std::size_t>(key >> 32);
      const auto j = static_cast<int>(key & 0xffffffffu);
      const std::size_t at = ws.pair_fill[i]++;
      ws.pair_i[at] = static_cast<int>(i);
      ws.pair_j[at] = j;
      ws.has_neighbours[i] = ws.has_neighbours[j] = 1;
    }
}

void order_pairs(const ClothModel& model, const XpbdContactRule& rule, XpbdWorkspace& ws, int begin, int end) {
  // each i's pairs by j: the list in (i, j) order, whatever the threads found first
  for (int i = begin; i < end; ++i) {
    const std::size_t first = ws.pair_start[i], last = ws.pair_start[i + 1];
    std::sort(ws.pair_j.begin() + static_cast<std::ptrdiff_t>(first),
              ws.pair_j.begin() + static_cast<std::ptrdiff_t>(last));
    for (std::size_t k = first; k < last; ++k) {
      const double rest = (model.rest_position[i] - model.rest_position[ws.pair_j[k]]).norm();
      ws.pair_distance[k] = std::min(rule.distance, rest);
    }
  }
}

void finish_build(XpbdWorkspace& ws) {
  ws.built = true;
  ++ws.builds;
}

void build_neighbours(const ClothModel& model, const ClothState& state, const XpbdContactRule& rule,
                      XpbdWorkspace& ws) {
  sort_into_cells(model, state, rule, ws, 1);
  find_pairs(model, state, rule, ws, 0, 0, model.particle_count);
  gather_pairs(ws, 1);
  order_pairs(model, rule, ws, 0, model.particle_count);
  finish_build(ws);
}

void project_contacts(const ClothModel& model, ClothState& state, const XpbdWorkspace& ws, double friction) {
  const double* w = model.free_weight.data();
  const std::size_t pairs = ws.pair_i.size();
  for (std::size_t k = 0; k < pairs; ++k) {
    const int i = ws.pair_i[k], j = ws.pair_j[k];
    Vec3 pi = state.get(i), pj = state.get(j);
    if (xpbd_contact(pi, pj, state.get_last(i), state.get_last(j), w[i], w[j], ws.pair_distance[k],
                     friction)) {
      state.set(i, pi);
      state.set(j, pj);
    }
  }
}

}  // namespace xpbd
}  // namespace clothsim
