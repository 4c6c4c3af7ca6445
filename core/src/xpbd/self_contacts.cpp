#include "self_contacts.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace clothsim {

namespace {

// xpbd_contact() itself, inlined into the list's loop (project_pairs).
[[gnu::always_inline]] inline bool contact(Vec3& pi, Vec3& pj, const Vec3& pi0, const Vec3& pj0, double wi,
                                           double wj, double distance, double friction) {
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

}  // namespace

bool xpbd_contact(Vec3& pi, Vec3& pj, const Vec3& pi0, const Vec3& pj0, double wi, double wj, double distance,
                  double friction) {
  return contact(pi, pj, pi0, pj0, wi, wj, distance, friction);
}

namespace {

XpbdContactRule contact_rule(double width, double height, int nw, int nh, double thickness) {
  const double spacing_x = width / std::max(1, nw - 1), spacing_y = height / std::max(1, nh - 1);
  XpbdContactRule rule;
  rule.distance = std::max(2.0 * thickness, 0.9 * std::min(spacing_x, spacing_y));
  rule.margin = 0.5 * rule.distance;
  rule.max_move = 0.5 * rule.distance;
  rule.slack = 0.5 * rule.margin;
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

// The grid's box: the bounds of the finite positions, in cells of at least
// `reach` (so a pair within reach lies in one 3 x 3 x 3 block of cells),
// made larger while the box would hold more than 8 cells a mass (a cloth
// spread wide, or blown up).
void place_grid(const ClothState& state, double reach, XpbdWorkspace& ws) {
  const int n = state.particle_count();
  const double *x = state.position[0].data(), *y = state.position[1].data(), *z = state.position[2].data();
  // the bounds over `lanes` interleaved masses then joined, so the loop
  // runs in vectors; a mass is finite where p - p is 0 on every axis
  constexpr int lanes = 8;
  constexpr double inf = std::numeric_limits<double>::infinity();
  double low[3][lanes], high[3][lanes];
  for (int axis = 0; axis < 3; ++axis)
    for (int l = 0; l < lanes; ++l) low[axis][l] = inf, high[axis][l] = -inf;
  const auto take = [&](int i, int l) {
    const double p[3] = {x[i], y[i], z[i]};
    const bool finite = (p[0] - p[0]) + (p[1] - p[1]) + (p[2] - p[2]) == 0.0;
    for (int axis = 0; axis < 3; ++axis) {
      low[axis][l] = finite && p[axis] < low[axis][l] ? p[axis] : low[axis][l];
      high[axis][l] = finite && high[axis][l] < p[axis] ? p[axis] : high[axis][l];
    }
  };
  int i = 0;
  for (; i + lanes <= n; i += lanes)
    for (int l = 0; l < lanes; ++l) take(i + l, l);
  for (int l = 0; i < n; ++i, ++l) take(i, l);
  std::array<double, 3> lo{inf, inf, inf}, hi{-inf, -inf, -inf};
  for (int axis = 0; axis < 3; ++axis)
    for (int l = 0; l < lanes; ++l) {
      lo[axis] = std::min(lo[axis], low[axis][l]);
      hi[axis] = std::max(hi[axis], high[axis][l]);
    }
  if (!(lo[0] <= hi[0])) lo = hi = {0.0, 0.0, 0.0};  // no finite mass
  const double most = 8.0 * n + 64.0;
  double size = reach;
  std::array<double, 3> cells{1.0, 1.0, 1.0};
  for (int tries = 0;; ++tries) {
    for (int axis = 0; axis < 3; ++axis) cells[axis] = std::floor((hi[axis] - lo[axis]) / size) + 1.0;
    if (cells[0] * cells[1] * cells[2] <= most) break;  // false for NaN too
    if (tries == 200) {                                 // bounds beyond any size: one cell
      size = std::numeric_limits<double>::infinity();
      cells = {1.0, 1.0, 1.0};
      break;
    }
    size *= 1.25;
  }
  ws.grid_origin = lo;
  ws.cell_size = size;
  for (int axis = 0; axis < 3; ++axis) ws.grid_cells[axis] = static_cast<std::uint32_t>(cells[axis]);
}

// The cell holding a position. A NaN coordinate counts as cell 0 and an
// infinite one as the box's edge: either way the mass is near nothing, its
// distances not being finite. Without a branch or a floor (a coordinate's
// cell is its truncation where it is not negative), so find_cells runs in
// vectors.
struct CellOf {
  double origin[3], size, last[3];
  int ny, nz;
  explicit CellOf(const XpbdWorkspace& ws)
      : origin{ws.grid_origin[0], ws.grid_origin[1], ws.grid_origin[2]},
        size(ws.cell_size),
        last{ws.grid_cells[0] - 1.0, ws.grid_cells[1] - 1.0, ws.grid_cells[2] - 1.0},
        ny(static_cast<int>(ws.grid_cells[1])),
        nz(static_cast<int>(ws.grid_cells[2])) {}
  std::uint32_t operator()(double x, double y, double z) const {
    const double p[3] = {x, y, z};
    int c[3];
    bool inside = true;
    for (int axis = 0; axis < 3; ++axis) {
      const double at = (p[axis] - origin[axis]) / size;
      inside = inside && at >= 0.0;  // false for NaN
      c[axis] = static_cast<int>(at >= 0.0 ? (at < last[axis] ? at : last[axis]) : 0.0);
    }
    return inside ? static_cast<std::uint32_t>((c[0] * ny + c[1]) * nz + c[2]) : 0u;
  }
};

}  // namespace

namespace {

// A pair's contact distance, min(rule.distance, its rest distance); the
// square root only where it can be below the rule's (most pairs are farther
// apart at rest).
double contact_distance(const ClothModel& model, const XpbdContactRule& rule, int i, int j) {
  const Vec3 apart = model.rest_position[i] - model.rest_position[j];
  const bool far = apart.squaredNorm() > (1.0 + 1e-9) * (rule.distance * rule.distance);
  return far ? rule.distance : std::min(rule.distance, apart.norm());
}

bool moved_less_than(const ClothState& state, const Coords& at, double margin) {
  return closed_in_less_than(displacements_since(state, at, 0, state.particle_count()), margin);
}

XpbdWorkspace::SearchBasis search_basis(const ClothModel& model, const XpbdContactRule& rule) {
  return {rule.distance,          rule.margin,         model.width, model.height,
          model.num_width_points, model.particle_count};
}

}  // namespace

Displacements displacements_since(const ClothState& state, const Coords& at, int begin, int end) {
  const double *x = state.position[0].data(), *y = state.position[1].data(), *z = state.position[2].data();
  const double *x0 = at[0].data(), *y0 = at[1].data(), *z0 = at[2].data();
  // the farthest move and the displacements' box, each over `lanes`
  // interleaved masses then joined, so the loop runs in vectors; a max or
  // min as `a < b ? b : a` drops a NaN as the mass-by-mass loop did
  constexpr int lanes = 8;
  double far2[lanes] = {}, lo[3][lanes] = {}, hi[3][lanes] = {};
  const auto take = [&](int i, int l) {
    const double m[3] = {x[i] - x0[i], y[i] - y0[i], z[i] - z0[i]};
    const double d2 = m[0] * m[0] + m[1] * m[1] + m[2] * m[2];
    far2[l] = far2[l] < d2 ? d2 : far2[l];
    for (int axis = 0; axis < 3; ++axis) {
      lo[axis][l] = m[axis] < lo[axis][l] ? m[axis] : lo[axis][l];
      hi[axis][l] = hi[axis][l] < m[axis] ? m[axis] : hi[axis][l];
    }
  };
  int i = begin;
  for (; i + lanes <= end; i += lanes)
    for (int l = 0; l < lanes; ++l) take(i + l, l);
  for (int l = 0; i < end; ++i, ++l) take(i, l);
  Displacements d;
  for (int l = 0; l < lanes; ++l) {
    d.farthest2 = std::max(d.farthest2, far2[l]);
    for (int axis = 0; axis < 3; ++axis) {
      d.low[axis] = std::min(d.low[axis], lo[axis][l]);
      d.high[axis] = std::max(d.high[axis], hi[axis][l]);
    }
  }
  return d;
}

Displacements joined(const Displacements& a, const Displacements& b) {
  Displacements d;
  d.farthest2 = std::max(a.farthest2, b.farthest2);
  for (int axis = 0; axis < 3; ++axis) {
    d.low[axis] = std::min(a.low[axis], b.low[axis]);
    d.high[axis] = std::max(a.high[axis], b.high[axis]);
  }
  return d;
}

bool closed_in_less_than(const Displacements& d, double margin) {
  double box2 = 0.0;
  for (int axis = 0; axis < 3; ++axis) box2 += (d.high[axis] - d.low[axis]) * (d.high[axis] - d.low[axis]);
  // NaN compares false: an unusable state rebuilds (and the stepper reports it)
  return 4.0 * d.farthest2 <= margin * margin || box2 <= margin * margin;
}

namespace {
Displacements threads_displacements(const XpbdWorkspace& ws, int threads) {
  Displacements d = ws.thread_displacements[0];
  for (int t = 1; t < threads; ++t) d = joined(d, ws.thread_displacements[t]);
  return d;
}
}  // namespace

bool neighbours_still_valid(const XpbdWorkspace& ws, const XpbdContactRule& rule, int threads) {
  return ws.built && closed_in_less_than(threads_displacements(ws, threads), rule.margin);
}

bool candidates_still_valid(const ClothModel& model, const XpbdContactRule& rule, const XpbdWorkspace& ws,
                            int threads) {
  return ws.searched && ws.candidate_basis == search_basis(model, rule) &&
         closed_in_less_than(threads_displacements(ws, threads), ws.candidate_slack);
}

bool neighbours_still_valid(const ClothState& state, const XpbdWorkspace& ws, const XpbdContactRule& rule) {
  return ws.built && moved_less_than(state, ws.built_at, rule.margin);
}

bool candidates_still_valid(const ClothModel& model, const ClothState& state, const XpbdContactRule& rule,
                            const XpbdWorkspace& ws) {
  return ws.searched && ws.candidate_basis == search_basis(model, rule) &&
         moved_less_than(state, ws.candidates_at, ws.candidate_slack);
}

double search_slack(const ClothState& state, const XpbdWorkspace& ws, const XpbdContactRule& rule,
                    bool frame_start) {
  const bool settling = frame_start && ws.built && moved_less_than(state, ws.built_at, rule.slack);
  return settling || ws.mends > ws.mends_at_search ? rule.slack : 0.0;
}

void place_cells(const ClothModel& model, const ClothState& state, const XpbdContactRule& rule, double slack,
                 XpbdWorkspace& ws, int threads) {
  const int n = model.particle_count;
  ws.candidate_slack = slack;
  ws.candidate_basis = search_basis(model, rule);
  place_grid(state, rule.distance + rule.margin + slack, ws);
  ws.cell_entries.resize(n);
  ws.entry_column.resize(n);
  ws.entry_row.resize(n);
  ws.mass_cell.resize(n);
  ws.mass_entry.resize(n);
  ws.has_neighbours.resize(n);
  ws.moved_since_grid.clear();  // a new grid: no entry behind
  ws.moved_mark.assign(n, 0);
  ws.mended.clear();
  ws.mended_mark.assign(n, 0);
  for (int axis = 0; axis < 3; ++axis) {
    ws.entry_position[axis].resize(n);
    ws.candidates_at[axis].resize(n);
  }
  if (ws.thread_pairs.size() < static_cast<std::size_t>(threads)) ws.thread_pairs.resize(threads);
  for (int t = 0; t < threads; ++t) ws.thread_pairs[t].clear();
}

void find_cells(const ClothState& state, XpbdWorkspace& ws, int begin, int end) {
  const double *x = state.position[0].data(), *y = state.position[1].data(), *z = state.position[2].data();
  const CellOf cell_of(ws);
  std::uint32_t* __restrict cell = ws.mass_cell.data();
  for (int i = begin; i < end; ++i) cell[i] = cell_of(x[i], y[i], z[i]);
}

void sort_by_cell(const ClothModel& model, const ClothState& state, XpbdWorkspace& ws) {
  const int n = model.particle_count;
  const std::uint32_t cells = ws.grid_cells[0] * ws.grid_cells[1] * ws.grid_cells[2];
  const double *x = state.position[0].data(), *y = state.position[1].data(), *z = state.position[2].data();
  // counting sort of the masses by cell: counts, their running sums (each
  // cell's end), then each mass placed just below its cell's end, which
  // leaves cell_start[c] at cell c's start and a cell's masses by index
  ws.cell_start.assign(cells + 1, 0);
  for (int i = 0; i < n; ++i) ++ws.cell_start[ws.mass_cell[i]];
  for (std::uint32_t c = 1; c <= cells; ++c) ws.cell_start[c] += ws.cell_start[c - 1];
  for (int i = n - 1; i >= 0; --i) {
    const std::uint32_t slot = --ws.cell_start[ws.mass_cell[i]];
    ws.cell_entries[slot] = i;
    ws.entry_column[slot] = i % model.num_width_points;
    ws.entry_row[slot] = i / model.num_width_points;
    ws.mass_entry[i] = slot;
    ws.entry_position[0][slot] = x[i];
    ws.entry_position[1][slot] = y[i];
    ws.entry_position[2][slot] = z[i];
  }
}

void sort_into_cells(const ClothModel& model, const ClothState& state, const XpbdContactRule& rule,
                     double slack, XpbdWorkspace& ws) {
  place_cells(model, state, rule, slack, ws, 1);
  find_cells(state, ws, 0, model.particle_count);
  sort_by_cell(model, state, ws);
}

void find_pairs(const XpbdContactRule& rule, XpbdWorkspace& ws, int thread, int begin, int end) {
  const double reach = rule.distance + rule.margin + ws.candidate_slack, reach2 = reach * reach;
  const std::uint32_t nx = ws.grid_cells[0], ny = ws.grid_cells[1], nz = ws.grid_cells[2];
  const double *ex = ws.entry_position[0].data(), *ey = ws.entry_position[1].data(),
               *ez = ws.entry_position[2].data();
  // a vector of this thread's own while it grows: the threads' vectors sit
  // side by side, and growing one in place writes a line the others write too
  std::vector<std::uint64_t> out;
  out.swap(ws.thread_pairs[thread]);
  // the entries cell by cell: a cell's masses share the runs they scan
  for (int cell_first = begin; cell_first < end;) {
    const std::uint32_t cell = ws.mass_cell[ws.cell_entries[cell_first]];
    const int cell_last = std::min(end, static_cast<int>(ws.cell_start[cell + 1]));
    const std::uint32_t cz = cell % nz, cy = cell / nz % ny, cx = cell / nz / ny;
    // the forward half of the cell's 3 x 3 x 3 block, so each pair is tested
    // once: the later entries of its own cell and the cell above, in a row,
    // then the three cells (z - 1 .. z + 1, again in a row) of four of the
    // eight columns around
    const std::uint32_t z_first = cz == 0 ? 0 : cz - 1, z_last = std::min(cz + 1, nz - 1);
    const std::uint32_t column_end = ws.cell_start[cell - cz + z_last + 1];
    std::uint32_t runs[4][2];
    int run_count = 0;
    constexpr int forward[4][2] = {{0, 1}, {1, -1}, {1, 0}, {1, 1}};
    for (const auto& [dx, dy] : forward) {
      const std::int64_t ax = static_cast<std::int64_t>(cx) + dx, ay = static_cast<std::int64_t>(cy) + dy;
      if (ax >= nx || ay < 0 || ay >= ny) continue;
      const auto base = static_cast<std::uint32_t>((ax * ny + ay) * nz);
      runs[run_count][0] = ws.cell_start[base + z_first];
      runs[run_count++][1] = ws.cell_start[base + z_last + 1];
    }
    for (int entry = cell_first; entry < cell_last; ++entry) {
      const int i = static_cast<int>(ws.cell_entries[entry]);
      const double xi = ex[entry], yi = ey[entry], zi = ez[entry];
      const int column = ws.entry_column[entry], row = ws.entry_row[entry];
      // the masses of entries [first, last) near i, but for its grid
      // neighbours (one row or column apart), which its springs hold
      const auto scan = [&](std::uint32_t first, std::uint32_t last) {
        // the near entries gathered without a branch (a test's outcome is a
        // coin toss to the predictor), then those few looked at
        constexpr std::uint32_t chunk = 64;
        std::uint32_t near[chunk];
        for (std::uint32_t start = first; start < last; start += chunk) {
          const std::uint32_t stop = std::min(last, start + chunk);
          std::uint32_t count = 0;
          for (std::uint32_t e = start; e < stop; ++e) {
            const double dx = xi - ex[e], dy = yi - ey[e], dz = zi - ez[e];
            near[count] = e;
            count += dx * dx + dy * dy + dz * dz < reach2;
          }
          for (std::uint32_t k = 0; k < count; ++k) {
            const std::uint32_t e = near[k];
            if (std::abs(column - ws.entry_column[e]) <= 1 && std::abs(row - ws.entry_row[e]) <= 1) continue;
            const int j = static_cast<int>(ws.cell_entries[e]);
            const int lo = std::min(i, j), hi = std::max(i, j);
            out.push_back(static_cast<std::uint64_t>(lo) << 32 | static_cast<std::uint32_t>(hi));
          }
        }
      };
      scan(entry + 1, column_end);
      for (int r = 0; r < run_count; ++r) scan(runs[r][0], runs[r][1]);
      ws.candidates_at[0][i] = xi, ws.candidates_at[1][i] = yi, ws.candidates_at[2][i] = zi;
    }
    cell_first = cell_last;
  }
  out.swap(ws.thread_pairs[thread]);
}

void gather_pairs(XpbdWorkspace& ws, int threads) {
  const std::size_t n = ws.has_neighbours.size();
  std::size_t total = 0;
  for (int t = 0; t < threads; ++t) total += ws.thread_pairs[t].size();
  ws.candidate_j.resize(total);
  // a counting sort by i: each i's pairs counted, the running sums (where
  // each i's pairs end), then each pair placed just below its i's end,
  // which leaves pair_start[i] at i's first pair
  ws.pair_start.assign(n + 1, 0);
  for (int t = 0; t < threads; ++t)
    for (std::uint64_t key : ws.thread_pairs[t]) ++ws.pair_start[(key >> 32) + 1];
  for (std::size_t i = 1; i <= n; ++i) ws.pair_start[i] += ws.pair_start[i - 1];
  ws.pair_fill.assign(ws.pair_start.begin(), ws.pair_start.end() - 1);
  for (int t = 0; t < threads; ++t)
    for (std::uint64_t key : ws.thread_pairs[t]) {
      const auto i = static_cast<std::size_t>(key >> 32);
      ws.candidate_j[ws.pair_fill[i]++] = static_cast<int>(key & 0xffffffffu);
    }
}

void order_pairs(XpbdWorkspace& ws, int begin, int end) {
  // each i's pairs by j: the candidates in (i, j) order, whatever the threads found first
  int* j = ws.candidate_j.data();
  for (int i = begin; i < end; ++i) {
    const std::size_t first = ws.pair_start[i], last = ws.pair_start[i + 1];
    if (last - first > 32) {
      std::sort(j + first, j + last);
    } else {  // a mass has a few candidates: an insertion sort, without std::sort's set-up
      for (std::size_t k = first + 1; k < last; ++k) {
        const int v = j[k];
        std::size_t m = k;
        for (; m > first && j[m - 1] > v; --m) j[m] = j[m - 1];
        j[m] = v;
      }
    }
  }
}

void finish_search(XpbdWorkspace& ws) {
  ws.searched = true;
  ws.mends_at_search = ws.mends;
  ws.grid_fresh = true;
  ++ws.searches;
}

Range selection_share(const XpbdWorkspace& ws, int thread, int threads) {
  // cut where the candidates before reach the thread's share of them
  const std::size_t n = ws.pair_start.size() - 1, total = ws.pair_start[n];
  const auto cut = [&](int t) {
    if (t >= threads) return static_cast<int>(n);
    const std::size_t want = total / threads * t;
    return static_cast<int>(std::lower_bound(ws.pair_start.begin(), ws.pair_start.end() - 1, want) -
                            ws.pair_start.begin());
  };
  return {cut(thread), cut(thread + 1)};
}

void select_share(const ClothModel& model, const ClothState& state, const XpbdContactRule& rule, XpbdWorkspace& ws,
                  int thread, Range masses) {
  const double reach = rule.distance + rule.margin, reach2 = reach * reach;
  const double *x = state.position[0].data(), *y = state.position[1].data(), *z = state.position[2].data();
  // this thread's own while it grows (as in find_pairs)
  XpbdWorkspace::Selection out;
  std::swap(out, ws.thread_selected[thread]);
  out.i.clear();
  out.j.clear();
  out.distance.clear();
  for (int i = masses.begin; i < masses.end; ++i) {
    for (std::size_t k = ws.pair_start[i]; k < ws.pair_start[i + 1]; ++k) {
      // the search's own test, (x_i - x_j)^2 being (x_j - x_i)^2 to the bit
      const int j = ws.candidate_j[k];
      const double dx = x[i] - x[j], dy = y[i] - y[j], dz = z[i] - z[j];
      if (!(dx * dx + dy * dy + dz * dz < reach2)) continue;
      out.i.push_back(i);
      out.j.push_back(j);
      out.distance.push_back(contact_distance(model, rule, i, j));
    }
  }
  std::swap(out, ws.thread_selected[thread]);
}

void join_selections(const ClothState& state, XpbdWorkspace& ws, int threads) {
  ws.pair_i.clear();
  ws.pair_j.clear();
  ws.pair_distance.clear();
  for (int t = 0; t < threads; ++t) {
    const XpbdWorkspace::Selection& part = ws.thread_selected[t];
    ws.pair_i.insert(ws.pair_i.end(), part.i.begin(), part.i.end());
    ws.pair_j.insert(ws.pair_j.end(), part.j.begin(), part.j.end());
    ws.pair_distance.insert(ws.pair_distance.end(), part.distance.begin(), part.distance.end());
  }
  std::fill(ws.has_neighbours.begin(), ws.has_neighbours.end(), 0);
  for (std::size_t k = 0; k < ws.pair_i.size(); ++k) ws.has_neighbours[ws.pair_i[k]] = ws.has_neighbours[ws.pair_j[k]] = 1;
  ws.built_at = state.position;
  ws.built = true;
  ++ws.builds;
  ws.grid_at_list = ws.grid_fresh;
  ws.grid_fresh = false;
  for (int i : ws.moved_since_grid) ws.moved_mark[i] = 0;
  ws.moved_since_grid.clear();
  ws.added.i.clear();
  ws.added.j.clear();
  ws.added.distance.clear();
}

void select_pairs(const ClothModel& model, const ClothState& state, const XpbdContactRule& rule, XpbdWorkspace& ws) {
  if (ws.thread_selected.empty()) ws.thread_selected.resize(1);
  select_share(model, state, rule, ws, 0, {0, model.particle_count});
  join_selections(state, ws, 1);
}

void build_neighbours(const ClothModel& model, const ClothState& state, const XpbdContactRule& rule,
                      XpbdWorkspace& ws, double slack) {
  sort_into_cells(model, state, rule, slack, ws);
  find_pairs(rule, ws, 0, 0, model.particle_count);
  gather_pairs(ws, 1);
  order_pairs(ws, 0, model.particle_count);
  finish_search(ws);
  select_pairs(model, state, rule, ws);
}

namespace {

// The cell of a position, each coordinate clamped into the grid (a position
// beyond the box is as near the entries as the edge cells are); false for a
// position that is not finite, which is near nothing.
bool clamped_cell(const XpbdWorkspace& ws, const Vec3& p, std::array<std::uint32_t, 3>& c) {
  for (int axis = 0; axis < 3; ++axis) {
    if (!std::isfinite(p[axis])) return false;
    const double at = std::floor((p[axis] - ws.grid_origin[axis]) / ws.cell_size);
    c[axis] = static_cast<std::uint32_t>(std::clamp(at, 0.0, double(ws.grid_cells[axis] - 1)));
  }
  return true;
}

bool grid_neighbours(int i, int j, int width) {
  return std::abs(i % width - j % width) <= 1 && std::abs(i / width - j / width) <= 1;
}

Vec3 built_position(const XpbdWorkspace& ws, int i) {
  return {ws.built_at[0][i], ws.built_at[1][i], ws.built_at[2][i]};
}

// The grid's entries within sqrt(reach2) of p in the 3 x 3 x 3 cells
// around its clamped cell, but for the masses `behind` marks (their
// entries are not at their positions): near(j) for each; after each x, y
// column, column(first, last) with the cells it took. False for a
// position that is not finite, which is near nothing.
template <class Near, class Column>
bool near_entries(const XpbdWorkspace& ws, const Vec3& p, double reach2,
                  const std::vector<std::uint8_t>& behind, Near&& near, Column&& column) {
  std::array<std::uint32_t, 3> c;
  if (!clamped_cell(ws, p, c)) return false;
  const std::uint32_t nx = ws.grid_cells[0], ny = ws.grid_cells[1], nz = ws.grid_cells[2];
  const std::uint32_t z_first = c[2] == 0 ? 0 : c[2] - 1, z_last = std::min(c[2] + 1, nz - 1);
  for (std::uint32_t ax = c[0] == 0 ? 0 : c[0] - 1; ax <= std::min(c[0] + 1, nx - 1); ++ax)
    for (std::uint32_t ay = c[1] == 0 ? 0 : c[1] - 1; ay <= std::min(c[1] + 1, ny - 1); ++ay) {
      const std::uint32_t base = (ax * ny + ay) * nz;
      for (std::uint32_t e = ws.cell_start[base + z_first]; e < ws.cell_start[base + z_last + 1]; ++e) {
        const int j = static_cast<int>(ws.cell_entries[e]);
        if (behind[j] != 0) continue;
        const double dx = p.x() - ws.entry_position[0][e], dy = p.y() - ws.entry_position[1][e],
                     dz = p.z() - ws.entry_position[2][e];
        if (dx * dx + dy * dy + dz * dz < reach2) near(j);
      }
      column(base + z_first, base + z_last);
    }
  return true;
}

// `masses` as (cell << 32 | mass) in order, each in the cell of its
// position in `at` (clamped into the grid); a mass whose position is not
// finite is left out, being near nothing.
void sort_by_cell_at(const XpbdWorkspace& ws, const std::vector<int>& masses, const Coords& at,
                     std::vector<std::uint64_t>& by_cell) {
  by_cell.clear();
  for (int j : masses) {
    std::array<std::uint32_t, 3> c;
    if (!clamped_cell(ws, Vec3(at[0][j], at[1][j], at[2][j]), c)) continue;
    const std::uint32_t cell = (c[0] * ws.grid_cells[1] + c[1]) * ws.grid_cells[2] + c[2];
    by_cell.push_back(static_cast<std::uint64_t>(cell) << 32 | static_cast<std::uint32_t>(j));
  }
  std::sort(by_cell.begin(), by_cell.end());
}

// visit(j) for each mass j of `by_cell` (sort_by_cell_at) in cells [first, last].
template <class Visit>
void masses_in_cells(const std::vector<std::uint64_t>& by_cell, std::uint32_t first, std::uint32_t last,
                     Visit&& visit) {
  auto it = std::lower_bound(by_cell.begin(), by_cell.end(), static_cast<std::uint64_t>(first) << 32);
  for (; it != by_cell.end() && (*it >> 32) <= last; ++it) visit(static_cast<int>(*it & 0xffffffffu));
}

// moved_mark's values: a mass moved since the grid (its entry is behind
// its built_at), and one of the update under way.
constexpr std::uint8_t entry_behind = 1, moving_now = 2;

// The pairs of a mass of the update at its new built_at, into
// ws.found_pairs: the grid's entries around it but for the masses moved
// since the grid (their entries are behind), then those masses in the
// cells around it; a pair of two masses of the update once, from the
// lower index.
void find_pairs_again(const ClothModel& model, const XpbdContactRule& rule, XpbdWorkspace& ws, int i) {
  const double reach = rule.distance + rule.margin, reach2 = reach * reach;
  const int width = model.num_width_points;
  const Vec3 p = built_position(ws, i);
  const auto add = [&](int j) {
    if (grid_neighbours(i, j, width)) return;
    ws.found_pairs.push_back(static_cast<std::uint64_t>(std::min(i, j)) << 32 |
                             static_cast<std::uint32_t>(std::max(i, j)));
  };
  const auto moved = [&](int j) {
    if (j == i || (ws.moved_mark[j] == moving_now && j < i)) return;
    const Vec3 d = p - built_position(ws, j);
    if (d.x() * d.x() + d.y() * d.y() + d.z() * d.z() < reach2) add(j);
  };
  near_entries(ws, p, reach2, ws.moved_mark, add, [&](std::uint32_t first, std::uint32_t last) {
    masses_in_cells(ws.moved_by_cell, first, last, moved);
  });
}

// The found pairs that are not listed yet into `added`, in (i, j) order.
void add_found_pairs(const ClothModel& model, const XpbdContactRule& rule, XpbdWorkspace& ws) {
  std::sort(ws.found_pairs.begin(), ws.found_pairs.end());
  const auto listed = [&](const std::vector<int>& pi, const std::vector<int>& pj, int i, int j) {
    const auto [first, last] = std::equal_range(pi.begin(), pi.end(), i);
    const auto js = pj.begin() + (first - pi.begin()), je = pj.begin() + (last - pi.begin());
    return std::binary_search(js, je, j);
  };
  const std::size_t before = ws.added.i.size();
  for (std::uint64_t key : ws.found_pairs) {
    const int i = static_cast<int>(key >> 32), j = static_cast<int>(key & 0xffffffffu);
    if (listed(ws.pair_i, ws.pair_j, i, j) || listed(ws.added.i, ws.added.j, i, j)) continue;
    ws.added.i.push_back(i);
    ws.added.j.push_back(j);
    ws.added.distance.push_back(contact_distance(model, rule, i, j));
    ws.has_neighbours[i] = ws.has_neighbours[j] = 1;
  }
  if (before == 0 || before == ws.added.i.size()) return;
  // the new ones merged into the earlier ones' order
  std::vector<std::size_t>& order = ws.added_order;
  order.resize(ws.added.i.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::inplace_merge(order.begin(), order.begin() + before, order.end(), [&](std::size_t a, std::size_t b) {
    return std::pair(ws.added.i[a], ws.added.j[a]) < std::pair(ws.added.i[b], ws.added.j[b]);
  });
  XpbdWorkspace::Selection& sorted = ws.added_sorted;
  sorted.i.clear();
  sorted.j.clear();
  sorted.distance.clear();
  for (std::size_t k : order) {
    sorted.i.push_back(ws.added.i[k]);
    sorted.j.push_back(ws.added.j[k]);
    sorted.distance.push_back(ws.added.distance[k]);
  }
  std::swap(ws.added, sorted);
}

}  // namespace

bool update_neighbours(const ClothModel& model, const ClothState& state, const XpbdContactRule& rule,
                       XpbdWorkspace& ws) {
  if (!ws.built || !ws.grid_at_list) return false;
  const int n = model.particle_count;
  const double half2 = 0.25 * rule.margin * rule.margin;
  // the masses that moved more than margin / 2 since their pairs were found
  // (a position that is not finite moved), and how many of them for the
  // first time since the grid
  ws.moving.clear();
  std::size_t first_time = 0;
  for (int i = 0; i < n; ++i) {
    const Vec3 d = state.get(i) - built_position(ws, i);
    if (d.squaredNorm() <= half2) continue;
    ws.moving.push_back(i);
    first_time += ws.moved_mark[i] == 0;
  }
  // past a sixteenth of the masses a new search costs less
  const std::size_t most = std::max<std::size_t>(64, static_cast<std::size_t>(n) / 16);
  if (ws.moving.empty() || ws.moved_since_grid.size() + first_time > most) return false;
  for (int i : ws.moving) {
    if (ws.moved_mark[i] == 0) ws.moved_since_grid.push_back(i);
    ws.moved_mark[i] = moving_now;
    for (int axis = 0; axis < 3; ++axis) ws.built_at[axis][i] = state.position[axis][i];
  }
  sort_by_cell_at(ws, ws.moved_since_grid, ws.built_at, ws.moved_by_cell);
  ws.found_pairs.clear();
  for (int i : ws.moving) find_pairs_again(model, rule, ws, i);
  add_found_pairs(model, rule, ws);
  for (int i : ws.moving) ws.moved_mark[i] = entry_behind;
  ++ws.updates;
  return true;
}

namespace {

// mended_mark's values: a mass mended since the search, and one of the mend under way.
constexpr std::uint8_t mended_earlier = 1, mending_now = 2;

Vec3 candidate_position(const XpbdWorkspace& ws, int i) {
  return {ws.candidates_at[0][i], ws.candidates_at[1][i], ws.candidates_at[2][i]};
}

// The candidates of mended mass i at its new candidates_at, into
// ws.mend_pairs (i < j or j < i, each as (lo << 32 | hi)): the grid's
// entries around it but for the mended masses (their entries are behind),
// then the mended masses in the cells around it.
void find_candidates_again(const ClothModel& model, XpbdWorkspace& ws, double reach2, int i) {
  const int width = model.num_width_points;
  const Vec3 p = candidate_position(ws, i);
  const auto add = [&](int j) {
    if (j == i || grid_neighbours(i, j, width)) return;
    ws.mend_pairs.push_back(static_cast<std::uint64_t>(std::min(i, j)) << 32 |
                            static_cast<std::uint32_t>(std::max(i, j)));
  };
  const auto mended = [&](int j) {
    const Vec3 d = p - candidate_position(ws, j);
    if (d.x() * d.x() + d.y() * d.y() + d.z() * d.z() < reach2) add(j);
  };
  near_entries(ws, p, reach2, ws.mended_mark, add, [&](std::uint32_t first, std::uint32_t last) {
    masses_in_cells(ws.mended_by_cell, first, last, mended);
  });
}

}  // namespace

bool mend_candidates(const ClothModel& model, const ClothState& state, const XpbdContactRule& rule,
                     XpbdWorkspace& ws) {
  if (!ws.searched || !(ws.candidate_slack > 0.0) || ws.candidate_basis != search_basis(model, rule))
    return false;
  const int n = model.particle_count;
  const double half2 = 0.25 * ws.candidate_slack * ws.candidate_slack;
  // the masses more than slack / 2 from their candidates_at (a position
  // that is not finite moved), and how many of them for the first time since the search
  ws.mending.clear();
  std::size_t first_time = 0;
  for (int i = 0; i < n; ++i) {
    if ((state.get(i) - candidate_position(ws, i)).squaredNorm() <= half2) continue;
    ws.mending.push_back(i);
    first_time += ws.mended_mark[i] == 0;
  }
  // past an eighth of the masses a search costs less
  const std::size_t most = std::max<std::size_t>(64, static_cast<std::size_t>(n) / 8);
  if (ws.mended.size() + first_time > most) return false;
  for (int i : ws.mending) {
    if (ws.mended_mark[i] == 0) ws.mended.push_back(i);
    ws.mended_mark[i] = mending_now;
    for (int axis = 0; axis < 3; ++axis) ws.candidates_at[axis][i] = state.position[axis][i];
  }
  sort_by_cell_at(ws, ws.mended, ws.candidates_at, ws.mended_by_cell);
  const double reach = rule.distance + rule.margin + ws.candidate_slack;
  ws.mend_pairs.clear();
  for (int i : ws.mending) find_candidates_again(model, ws, reach * reach, i);
  std::sort(ws.mend_pairs.begin(), ws.mend_pairs.end());
  ws.mend_pairs.erase(std::unique(ws.mend_pairs.begin(), ws.mend_pairs.end()), ws.mend_pairs.end());
  // each i's candidates again: the pairs of a mass of this mend are the
  // ones it found (the others' pairs with it left out), merged in j order
  ws.merged_start.resize(n + 1);
  ws.merged_j.clear();
  ws.merged_j.reserve(ws.candidate_j.size() + ws.mend_pairs.size());
  std::size_t k = 0;
  for (int i = 0; i < n; ++i) {
    ws.merged_start[i] = ws.merged_j.size();
    const bool mending = ws.mended_mark[i] == mending_now;
    const int *j = ws.candidate_j.data() + ws.pair_start[i],
              *j_end = ws.candidate_j.data() + ws.pair_start[i + 1];
    if (mending) j = j_end;
    const auto keep_up_to = [&](int limit) {
      for (; j < j_end && *j < limit; ++j)
        if (ws.mended_mark[*j] != mending_now) ws.merged_j.push_back(*j);
    };
    for (; k < ws.mend_pairs.size() && static_cast<int>(ws.mend_pairs[k] >> 32) == i; ++k) {
      const int found = static_cast<int>(ws.mend_pairs[k] & 0xffffffffu);
      keep_up_to(found);
      ws.merged_j.push_back(found);
    }
    keep_up_to(std::numeric_limits<int>::max());
  }
  ws.merged_start[n] = ws.merged_j.size();
  std::swap(ws.merged_start, ws.pair_start);
  std::swap(ws.merged_j, ws.candidate_j);
  for (int i : ws.mending) ws.mended_mark[i] = mended_earlier;
  ++ws.mends;
  return true;
}

namespace {

// The contacts of pairs (pi[k], pj[k]) at distances dist[k], in order.
void project_pairs(const ClothModel& model, ClothState& state, const std::vector<int>& pi,
                   const std::vector<int>& pj, const std::vector<double>& dist, double friction) {
  const double* w = model.free_weight.data();
  const std::size_t pairs = pi.size();
  const double *x = state.position[0].data(), *y = state.position[1].data(), *z = state.position[2].data();
  for (std::size_t k = 0; k < pairs; ++k) {
    const int i = pi[k], j = pj[k];
    // most listed pairs are apart: a test a hair wider than xpbd_contact's
    // own, whatever order its sum takes, skips them
    const double dx = x[i] - x[j], dy = y[i] - y[j], dz = z[i] - z[j], reach = dist[k];
    if (dx * dx + dy * dy + dz * dz > (1.0 + 1e-9) * (reach * reach)) continue;
    Vec3 a = state.get(i), b = state.get(j);
    if (contact(a, b, state.get_last(i), state.get_last(j), w[i], w[j], reach, friction)) {
      state.set(i, a);
      state.set(j, b);
    }
  }
}

}  // namespace

void project_contacts(const ClothModel& model, ClothState& state, const XpbdWorkspace& ws, double friction) {
  project_pairs(model, state, ws.pair_i, ws.pair_j, ws.pair_distance, friction);
  project_pairs(model, state, ws.added.i, ws.added.j, ws.added.distance, friction);
}

}  // namespace xpbd
}  // namespace clothsim
