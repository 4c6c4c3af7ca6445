#include "clothsim/obj_export.h"

#include <cstdio>
#include <vector>

#include "clothsim/atomic_file.h"
#include "clothsim/cloth_mesh.h"
#include "clothsim/tearing.h"

namespace clothsim {

std::string cloth_to_obj(const ClothModel& model, const ClothState& state) {
  std::vector<Vec3> normals;
  compute_vertex_normals(model, state, normals);
  std::string out;
  out.reserve(static_cast<std::size_t>(model.particle_count) * 110 + model.triangles.size() * 40);
  char line[160];
  auto append = [&](int len) { out.append(line, static_cast<std::size_t>(len)); };
  append(std::snprintf(line, sizeof line, "# clothsim %d x %d, t = %.6f s\n", model.num_width_points,
                       model.num_height_points, state.time));
  for (int i = 0; i < model.particle_count; ++i) {
    const Vec3 p = state.get(i);
    append(std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", p.x(), p.y(), p.z()));
  }
  for (const Vec3& nrm : normals)
    append(std::snprintf(line, sizeof line, "vn %.6f %.6f %.6f\n", nrm.x(), nrm.y(), nrm.z()));
  for (const Vec2& t : model.uv) append(std::snprintf(line, sizeof line, "vt %.6f %.6f\n", t.x(), t.y()));
  // OBJ indices start at 1; vertex, uv and normal share mass i's index.
  // Torn triangles are left out, so the exported cloth splits where it tore.
  for (std::size_t t = 0; t < model.triangles.size(); ++t) {
    if (!triangle_intact(model, state, t)) continue;
    const auto& [a, b, c] = model.triangles[t];
    append(std::snprintf(line, sizeof line, "f %d/%d/%d %d/%d/%d %d/%d/%d\n", a + 1, a + 1, a + 1,
                         b + 1, b + 1, b + 1, c + 1, c + 1, c + 1));
  }
  return out;
}

void write_obj(const std::filesystem::path& path, const ClothModel& model, const ClothState& state) {
  write_file_atomically(path, cloth_to_obj(model, state));
}

std::filesystem::path obj_frame_path(const std::filesystem::path& dir, long frame) {
  char name[48];
  std::snprintf(name, sizeof name, "frame_%06ld.obj", frame);
  return dir / name;
}

}  // namespace clothsim
