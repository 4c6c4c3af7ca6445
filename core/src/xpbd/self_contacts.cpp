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

XpbdContactRule xpbd_contact_rule(const ClothModel& model) {
  const double spacing_x = model.width / std::max(1, model.num_width_points - 1);
  const double spacing_y = model.height / std::max(1, model.num_height_points - 1);
  XpbdContactRule rule;
  rule.distance = std::max(2.0 * model.thickness, 0.9 * std::min(spacing_x, spacing_y));
  rule.margin = rule.distance;
  rule.max_move = 0.5 * rule.distance;
  return rule;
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
  // each mass against every mass of its 3 x 3 x 3 block of cells, keeping
  // the later ones (j > i), sorted: the masses in index order then give the
  // whole list in (i, j) order with no sort of it
  for (int i = begin; i < end; ++i) {
    const Cell c = ws.mass_cell[i];
    const double xi = x[i], yi = y[i], zi = z[i];
    const std::size_t first = out.size();
    bool near = false;
    for (int m = 0; m < 27; ++m) {
      const Cell nc{c.x + m % 3 - 1, c.y + m / 3 % 3 - 1, c.z + m / 9 - 1};
      const std::uint64_t key = pack(nc);
      const std::uint32_t b = bucket_of(nc, mask);
      for (std::uint32_t e = ws.cell_start[b]; e < ws.cell_start[b + 1]; ++e) {
        // the entry's own copy of the position: a bucket's masses read in a row
        const auto& q = ws.entry_position[e];
        const double dx = xi - q[0], dy = yi - q[1], dz = zi - q[2];
        if (dx * dx + dy * dy + dz * dz >= reach2 || ws.entry_cell[e] != key) continue;
        const int j = static_cast<int>(ws.cell_entries[e]);
        // grid neighbours (one row or column apart) are held by their springs
        if (std::abs(i % width - j % width) <= 1 && std::abs(i / width - j / width) <= 1) continue;
        near = true;
        if (j > i) out.push_back(static_cast<std::uint64_t>(i) << 32 | static_cast<std::uint32_t>(j));
      }
    }
    std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
    ws.has_neighbours[i] = near;
    for (int axis = 0; axis < 3; ++axis) ws.built_at[axis][i] = state.position[axis][i];
  }
}

void size_pair_list(XpbdWorkspace& ws, int threads) {
  std::size_t total = 0;
  ws.thread_pairs_at.resize(threads + 1);
  for (int t = 0; t < threads; ++t) {
    ws.thread_pairs_at[t] = total;
    total += ws.thread_pairs[t].size();
  }
  ws.thread_pairs_at[threads] = total;
  ws.pair_i.resize(total);
  ws.pair_j.resize(total);
  ws.pair_distance.resize(total);
}

void write_pairs(const ClothModel& model, const XpbdContactRule& rule, XpbdWorkspace& ws, int thread) {
  const std::vector<std::uint64_t>& mine = ws.thread_pairs[thread];
  const std::size_t at = ws.thread_pairs_at[thread];
  for (std::size_t k = 0; k < mine.size(); ++k) {
    const int i = static_cast<int>(mine[k] >> 32), j = static_cast<int>(mine[k] & 0xffffffffu);
    ws.pair_i[at + k] = i;
    ws.pair_j[at + k] = j;
    const double rest = (model.rest_position[i] - model.rest_position[j]).norm();
    ws.pair_distance[at + k] = std::min(rule.distance, rest);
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
  size_pair_list(ws, 1);
  write_pairs(model, rule, ws, 0);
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
