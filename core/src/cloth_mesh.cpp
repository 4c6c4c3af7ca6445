#include "clothsim/cloth_mesh.h"

#include "clothsim/tearing.h"

namespace clothsim {

void compute_vertex_normals(const ClothModel& model, const ClothState& state,
                            std::vector<Vec3>& normals) {
  normals.assign(model.particle_count, Vec3::Zero());
  // The cross product's length is twice the triangle's area: summing the raw
  // cross products weights each triangle by its area.
  for (std::size_t t = 0; t < model.triangles.size(); ++t) {
    if (!triangle_intact(model, state, t)) continue;
    const auto& [a, b, c] = model.triangles[t];
    const Vec3 pa = state.get(a);
    const Vec3 area_normal = (state.get(b) - pa).cross(state.get(c) - pa);
    normals[a] += area_normal;
    normals[b] += area_normal;
    normals[c] += area_normal;
  }
  for (Vec3& nrm : normals) {
    const double len = nrm.norm();
    nrm = len > 0.0 ? Vec3(nrm / len) : Vec3(0, 1, 0);
  }
}

}  // namespace clothsim
