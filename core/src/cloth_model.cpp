#include "clothsim/cloth_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "clothsim/errors.h"

namespace clothsim {
namespace {

struct FamilyShape {
  SpringType type;
  int dx, dy;  // grid step from a to b
};

// Part 1: structural (left, above), shearing (upper-left, upper-right),
// bending (two left, two above). "Above" is the previous row (y - 1).
constexpr std::array<FamilyShape, spring_family_count> family_shapes{{
    {SpringType::structural, -1, 0},
    {SpringType::structural, 0, -1},
    {SpringType::shearing, -1, -1},
    {SpringType::shearing, 1, -1},
    {SpringType::bending, -2, 0},
    {SpringType::bending, 0, -2},
}};

// Uniform in [-1/1000, 1/1000] from the 53 high bits of a 64-bit Mersenne
// twister: mt19937_64's output is fixed by the standard, so the same seed
// gives the same cloth, bit for bit, with any standard library.
double vertical_offset(std::mt19937_64& rng) {
  const double unit = static_cast<double>(rng() >> 11) * 0x1.0p-53;  // [0, 1)
  return (2.0 * unit - 1.0) / 1000.0;
}

void validate_spec(const ClothSpec& spec) {
  if (!(spec.width > 0) || !(spec.height > 0))
    throw ParamError("cloth width and height must be positive");
  if (spec.num_width_points < 1 || spec.num_height_points < 1)
    throw ParamError("cloth needs at least one point in each direction");
  if (!(spec.thickness >= 0)) throw ParamError("cloth thickness must be >= 0");
  for (const auto& [x, y] : spec.pinned) {
    if (x < 0 || x >= spec.num_width_points || y < 0 || y >= spec.num_height_points)
      throw ParamError("pinned index [" + std::to_string(x) + ", " + std::to_string(y) +
                       "] is outside the grid");
  }
}

void place_masses(const ClothSpec& spec, ClothModel& m) {
  const int n = spec.num_width_points, rows = spec.num_height_points;
  // First mass at (0, 0), last at (width, height) of the varying plane.
  const double step_u = n > 1 ? spec.width / (n - 1) : 0.0;
  const double step_v = rows > 1 ? spec.height / (rows - 1) : 0.0;
  std::mt19937_64 rng(spec.seed);
  m.rest_position.resize(m.particle_count);
  m.uv.resize(m.particle_count);
  for (int y = 0; y < rows; ++y) {
    for (int x = 0; x < n; ++x) {
      const double u = x * step_u, v = y * step_v;
      m.rest_position[m.index(x, y)] = spec.orientation == Orientation::horizontal
                                           ? Vec3(u, 1.0, v)
                                           : Vec3(u, v, vertical_offset(rng));
      m.uv[m.index(x, y)] = Vec2(n > 1 ? double(x) / (n - 1) : 0.0,
                                 rows > 1 ? double(y) / (rows - 1) : 0.0);
    }
  }
}

void build_springs(ClothModel& m) {
  const int n = m.num_width_points, rows = m.num_height_points;
  // the flat list's exact length, so it holds no spare capacity (up to 2x)
  std::size_t springs = 0;
  for (const FamilyShape& shape : family_shapes)
    springs += static_cast<std::size_t>(std::max(0, n - std::abs(shape.dx))) * std::max(0, rows - std::abs(shape.dy));
  m.spring_a.reserve(springs);
  m.spring_b.reserve(springs);
  m.spring_rest_length.reserve(springs);
  m.spring_type.reserve(springs);
  for (int f = 0; f < spring_family_count; ++f) {
    SpringFamily& fam = m.spring_families[f];
    fam.type = family_shapes[f].type;
    fam.dx = family_shapes[f].dx;
    fam.dy = family_shapes[f].dy;
    fam.offset = -(fam.dx + static_cast<std::ptrdiff_t>(fam.dy) * n);
    fam.rest_length.assign(m.particle_count, 0.0);
    fam.exists.assign(m.particle_count, 0.0);
    fam.provot_limit_squared.assign(m.particle_count, std::numeric_limits<float>::infinity());
    for (int y = 0; y < rows; ++y) {
      for (int x = 0; x < n; ++x) {
        const int bx = x + fam.dx, by = y + fam.dy;
        if (bx < 0 || bx >= n || by < 0 || by >= rows) continue;
        const int a = m.index(x, y), b = m.index(bx, by);
        fam.exists[a] = 1.0;
        fam.rest_length[a] = (m.rest_position[a] - m.rest_position[b]).norm();
        const double max_len = 1.1 * fam.rest_length[a];  // as provot_correct computes it
        float limit = static_cast<float>(max_len * max_len);
        if (limit > max_len * max_len) limit = std::nextafter(limit, 0.0f);
        fam.provot_limit_squared[a] = limit;
      }
    }
    // The flat list, in the same order the step visits the family.
    for (int a = 0; a < m.particle_count; ++a) {
      if (fam.exists[a] == 0.0) continue;
      m.spring_a.push_back(a);
      m.spring_b.push_back(static_cast<int>(a - fam.offset));
      m.spring_rest_length.push_back(fam.rest_length[a]);
      m.spring_type.push_back(fam.type);
    }
  }
}

void build_triangles(ClothModel& m) {
  m.triangles.reserve(2 * static_cast<std::size_t>(std::max(0, m.num_width_points - 1)) *
                      std::max(0, m.num_height_points - 1));
  for (int y = 0; y + 1 < m.num_height_points; ++y) {
    for (int x = 0; x + 1 < m.num_width_points; ++x) {
      const int p00 = m.index(x, y), p10 = m.index(x + 1, y);
      const int p01 = m.index(x, y + 1), p11 = m.index(x + 1, y + 1);
      m.triangles.push_back({p00, p01, p10});
      m.triangles.push_back({p10, p01, p11});
    }
  }
}

}  // namespace

std::size_t ClothModel::spring_count(SpringType type) const {
  std::size_t count = 0;
  for (SpringType t : spring_type) count += (t == type);
  return count;
}

double ClothModel::point_mass(const SimParams& params) const {
  return width * height * params.density / num_width_points / num_height_points;
}

Vec3 ClothModel::hash_box_size() const {
  const double w = 3.0 * width / num_width_points;
  const double h = 3.0 * height / num_height_points;
  return {w, h, std::max(w, h)};
}

void ClothModel::set_pinned(int i, bool pin) {
  pinned.at(i) = pin ? 1 : 0;
  free_weight.at(i) = pin ? 0.0 : 1.0;
}

ClothState ClothModel::initial_state() const {
  ClothState s;
  for (int axis = 0; axis < 3; ++axis) {
    s.position[axis].resize(particle_count);
    for (int i = 0; i < particle_count; ++i) s.position[axis][i] = rest_position[i][axis];
  }
  s.last_position = s.position;
  for (int f = 0; f < spring_family_count; ++f)
    s.spring_alive[f].assign(spring_families[f].exists.begin(), spring_families[f].exists.end());
  return s;
}

ClothModel build_cloth_model(const ClothSpec& spec) {
  validate_spec(spec);
  ClothModel m;
  m.num_width_points = spec.num_width_points;
  m.num_height_points = spec.num_height_points;
  m.particle_count = spec.num_width_points * spec.num_height_points;
  m.width = spec.width;
  m.height = spec.height;
  m.thickness = spec.thickness;
  m.orientation = spec.orientation;
  place_masses(spec, m);
  m.pinned.assign(m.particle_count, 0);
  for (const auto& [x, y] : spec.pinned) m.pinned[m.index(x, y)] = 1;
  m.free_weight.resize(m.particle_count);
  for (int i = 0; i < m.particle_count; ++i) m.free_weight[i] = m.pinned[i] ? 0.0 : 1.0;
  build_springs(m);
  build_triangles(m);
  return m;
}

}  // namespace clothsim
