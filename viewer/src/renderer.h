#pragma once
// Draws the cloth and the colliders in one of the three shading modes.
// Static buffers (indices, collider meshes) are made when a scene is set; the
// cloth's vertices are updated in place each frame with glBufferSubData.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "clothsim/cloth_model.h"
#include "clothsim/cloth_state.h"
#include "clothsim/colliders.h"
#include "clothsim/sim_params.h"
#include "clothsim_viewer/appearance.h"
#include "clothsim_viewer/camera.h"
#include "clothsim_viewer/mesh_buffers.h"
#include "gl.h"
#include "shader_program.h"

namespace clothsim {

// One vertex buffer drawn two ways: as triangles and as lines (one VAO each).
class GpuMesh {
 public:
  GpuMesh();
  ~GpuMesh();
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;

  // Replaces the whole mesh (scene changes only).
  void set(const MeshData& mesh);
  // Replaces only the triangle and line indices (the cloth after springs tore).
  void set_indices(const std::vector<std::uint32_t>& triangles, const std::vector<std::uint32_t>& lines);
  // Overwrites the vertices in place; `vertices` must have the size given to set().
  void update_vertices(const std::vector<float>& vertices);
  void draw_triangles() const;
  void draw_lines() const;                  // every line
  void draw_lines(const IndexRange&) const; // a range of the line indices

 private:
  GLuint vbo_ = 0, triangle_ebo_ = 0, line_ebo_ = 0, triangle_vao_ = 0, line_vao_ = 0;
  std::size_t vertex_floats_ = 0, vertex_capacity_ = 0;
  GLsizei triangle_count_ = 0, line_count_ = 0;
};

class Renderer {
 public:
  // Compiles the wireframe, normals and shaded programs from `shader_dir`.
  explicit Renderer(const std::filesystem::path& shader_dir);

  void set_scene(const ClothModel& model, const Colliders& colliders, const ClothState& state);
  // New positions and normals; new indices too when springs tore (or came back on restart).
  void update_cloth(const ClothModel& model, const ClothState& state);
  // Where each collider is drawn: its pose at `time` (same counts as set_scene's).
  void update_colliders(const Colliders& colliders, double time);
  void draw(const OrbitCamera& camera, const SimParams& params, const Appearance& appearance,
            int framebuffer_width, int framebuffer_height);

 private:
  void set_camera(ShaderProgram& program, const OrbitCamera& camera, double aspect);

  std::unique_ptr<ShaderProgram> wireframe_, normals_, shaded_;
  GpuMesh cloth_, sphere_;
  std::vector<std::unique_ptr<GpuMesh>> planes_;
  std::vector<std::unique_ptr<GpuMesh>> shapes_;  // boxes, capsules, meshes, in world space
  // model matrices, in set_scene's order: the poses of the last update_colliders
  std::vector<std::array<float, 16>> sphere_models_, plane_models_, shape_models_;
  WireframeIndices wireframe_indices_;
  // the state the index buffers were built for: rebuilt when springs tore or a restart went back
  int drawn_torn_springs_ = 0;
  std::uint64_t drawn_step_count_ = 0;
  std::vector<Vec3> normals_scratch_;
  std::vector<float> vertex_scratch_;
  Vec3 light_position_{0, 3, 2};
};

}  // namespace clothsim
