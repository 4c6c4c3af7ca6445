#pragma once
// Draws the cloth and the colliders in one of the shading modes (docs/shading.md):
// lines, normals, or the lit modes, which share one shader (shaded.vert/.frag),
// the fabric textures, the sky cube map and a shadow map.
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
#include "shadow_map.h"
#include "texture.h"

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
  // Adds (or replaces) a u v per vertex as attribute 2 (the cloth only).
  void set_uvs(const std::vector<float>& uvs);
  void draw_triangles() const;
  void draw_lines() const;                  // every line
  void draw_lines(const IndexRange&) const; // a range of the line indices

 private:
  GLuint vbo_ = 0, triangle_ebo_ = 0, line_ebo_ = 0, triangle_vao_ = 0, line_vao_ = 0, uv_vbo_ = 0;
  std::size_t vertex_floats_ = 0, vertex_capacity_ = 0;
  GLsizei triangle_count_ = 0, line_count_ = 0;
};

class Renderer {
 public:
  // Compiles the programs from `shader_dir` and reads the textures from
  // `texture_dir` (fabric_albedo.png, fabric_height.png, sky_*.png). Throws
  // clothsim::Error naming a shader or texture file that cannot be read.
  Renderer(const std::filesystem::path& shader_dir, const std::filesystem::path& texture_dir);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  void set_scene(const ClothModel& model, const Colliders& colliders, const ClothState& state);
  // The cloth's albedo: `png`, or the shipped fabric when empty. Throws
  // clothsim::Error naming the file when it cannot be read (the last one stays).
  void use_albedo(const std::filesystem::path& png);
  // New positions and normals; new indices too when springs tore (or came back on restart).
  void update_cloth(const ClothModel& model, const ClothState& state);
  // Where each collider is drawn: its pose at `time` (same counts as set_scene's).
  void update_colliders(const Colliders& colliders, double time);
  void draw(const OrbitCamera& camera, const SimParams& params, const Appearance& appearance,
            int framebuffer_width, int framebuffer_height);

 private:
  void set_camera(ShaderProgram& program, const OrbitCamera& camera, double aspect);
  void draw_wireframe(const SimParams& params);
  void draw_shadow_map(const Appearance& appearance);
  void draw_sky(const OrbitCamera& camera, double aspect);
  void draw_lit(const OrbitCamera& camera, const Appearance& appearance, double aspect);
  void draw_colliders(ShaderProgram& program);
  // Every collider's mesh with its pose as u_model, drawn by draw(mesh); planes when asked.
  template <class Draw>
  void for_each_collider_mesh(ShaderProgram& program, bool with_planes, Draw draw);

  std::unique_ptr<ShaderProgram> wireframe_, normals_, shaded_, depth_, skybox_;
  std::filesystem::path shipped_albedo_;
  Texture albedo_, height_, environment_;
  ShadowMap shadow_map_;
  GLuint empty_vao_ = 0;  // the sky's triangle has no vertex buffer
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
  Mat4 light_view_projection_ = Mat4::Identity();  // world to the shadow map's clip space
  Vec3 shadow_centre_{0, 0, 0};                     // the sphere the shadow map covers
  double shadow_radius_ = 1.0;
};

}  // namespace clothsim
