// StepWorkspace (step.h): the solvers' scratch memory, sized once per model.
#include <algorithm>

#include "clothsim/stage_team.h"
#include "clothsim/step.h"

namespace clothsim {
namespace {

std::ptrdiff_t max_family_offset(const ClothModel& model) {
  std::ptrdiff_t m = 0;
  for (const SpringFamily& f : model.spring_families) m = std::max(m, f.offset);
  return m;
}

}  // namespace

StepWorkspace::StepWorkspace(const ClothModel& model, Solver solver) {
  if (solver == Solver::verlet) size_for_verlet(model);
  // wind: per-triangle thirds, per-mass sums, and the triangles around each mass
  const int tris = static_cast<int>(model.triangles.size());
  for (auto& axis : triangle_wind_force) axis.assign(tris, 0.0);
  for (auto& axis : wind_force) axis.assign(model.particle_count, 0.0);
  vertex_triangle_start.assign(model.particle_count + 1, 0);
  for (const auto& tri : model.triangles)
    for (int v : tri) ++vertex_triangle_start[v + 1];
  for (int i = 0; i < model.particle_count; ++i) vertex_triangle_start[i + 1] += vertex_triangle_start[i];
  vertex_triangles.assign(vertex_triangle_start.back(), 0);
  std::vector<int> fill(vertex_triangle_start.begin(), vertex_triangle_start.end() - 1);
  for (int t = 0; t < tris; ++t)
    for (int v : model.triangles[t]) vertex_triangles[fill[v]++] = t;
}

void StepWorkspace::size_for_verlet(const ClothModel& model) {
  // Padded by the largest offset so the Verlet gather can read slot
  // p + offset without a bounds test: the padding stays zero.
  const std::size_t padded = model.particle_count + max_family_offset(model);
  const std::size_t n = model.particle_count;
  // the carried hints may come back empty from a viewer's history
  if (carried.bucket_touched_last_step.size() != n) carried.bucket_touched_last_step.assign(n, 0);
  if (family_force[0][0].size() == padded && push_count.size() == n) return;
  for (Coords& force : family_force)
    for (auto& axis : force) axis.assign(padded, 0.0);
  for (auto& axis : push_sum) axis.assign(n, 0.0);
  push_count.assign(n, 0);
  // a part per thread the machine runs, up to parts_limit (a larger team sorts in that many parts)
  hash.reserve(model.particle_count, std::min(machine_thread_count(), SpatialHash::parts_limit));
  robust = RobustSelfCollisionWorkspace(model);
}

}  // namespace clothsim
