#include "renderer.h"

#include <array>

#include "clothsim/cloth_metrics.h"

namespace clothsim {
namespace {

constexpr float background[3] = {0.13f, 0.14f, 0.16f};
constexpr float collider_color[3] = {0.62f, 0.64f, 0.66f};
constexpr float collider_line_color[3] = {0.45f, 0.47f, 0.50f};
// structural, shearing, bending
constexpr float spring_colors[spring_type_count][3] = {
    {0.92f, 0.92f, 0.92f}, {0.35f, 0.65f, 1.00f}, {1.00f, 0.65f, 0.25f}};
constexpr std::array<float, 16> identity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

std::array<float, 16> to_floats(const Mat4& m) {
  std::array<float, 16> out;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out[c * 4 + r] = static_cast<float>(m(r, c));  // column-major
  return out;
}

void bind_layout() {
  constexpr GLsizei stride = floats_per_vertex * sizeof(float);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(3 * sizeof(float)));
}

}  // namespace

GpuMesh::GpuMesh() {
  glGenBuffers(1, &vbo_);
  glGenBuffers(1, &triangle_ebo_);
  glGenBuffers(1, &line_ebo_);
  glGenVertexArrays(1, &triangle_vao_);
  glGenVertexArrays(1, &line_vao_);
  const GLuint vaos[2] = {triangle_vao_, line_vao_};
  const GLuint ebos[2] = {triangle_ebo_, line_ebo_};
  for (int k = 0; k < 2; ++k) {
    glBindVertexArray(vaos[k]);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    bind_layout();
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebos[k]);
  }
  glBindVertexArray(0);
}

GpuMesh::~GpuMesh() {
  glDeleteVertexArrays(1, &triangle_vao_);
  glDeleteVertexArrays(1, &line_vao_);
  const GLuint buffers[3] = {vbo_, triangle_ebo_, line_ebo_};
  glDeleteBuffers(3, buffers);
}

void GpuMesh::set(const MeshData& mesh) {
  vertex_floats_ = mesh.vertices.size();
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  if (vertex_floats_ > vertex_capacity_) {
    // storage grows only when a larger scene arrives; otherwise it is overwritten in place
    glBufferData(GL_ARRAY_BUFFER, vertex_floats_ * sizeof(float), mesh.vertices.data(), GL_DYNAMIC_DRAW);
    vertex_capacity_ = vertex_floats_;
  } else if (vertex_floats_ > 0) {
    glBufferSubData(GL_ARRAY_BUFFER, 0, vertex_floats_ * sizeof(float), mesh.vertices.data());
  }
  set_indices(mesh.triangles, mesh.lines);
}

void GpuMesh::set_indices(const std::vector<std::uint32_t>& triangles, const std::vector<std::uint32_t>& lines) {
  // element buffers are bound through their VAOs
  glBindVertexArray(triangle_vao_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, triangles.size() * sizeof(std::uint32_t), triangles.data(), GL_STATIC_DRAW);
  glBindVertexArray(line_vao_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, lines.size() * sizeof(std::uint32_t), lines.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  triangle_count_ = static_cast<GLsizei>(triangles.size());
  line_count_ = static_cast<GLsizei>(lines.size());
}

void GpuMesh::update_vertices(const std::vector<float>& vertices) {
  const std::size_t n = std::min(vertices.size(), vertex_floats_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferSubData(GL_ARRAY_BUFFER, 0, n * sizeof(float), vertices.data());
}

void GpuMesh::draw_triangles() const {
  if (triangle_count_ == 0) return;
  glBindVertexArray(triangle_vao_);
  glDrawElements(GL_TRIANGLES, triangle_count_, GL_UNSIGNED_INT, nullptr);
}

void GpuMesh::draw_lines() const { draw_lines(IndexRange{0, static_cast<std::uint32_t>(line_count_)}); }

void GpuMesh::draw_lines(const IndexRange& range) const {
  if (range.count == 0) return;
  glBindVertexArray(line_vao_);
  glDrawElements(GL_LINES, static_cast<GLsizei>(range.count), GL_UNSIGNED_INT,
                 reinterpret_cast<const void*>(std::size_t(range.first) * sizeof(std::uint32_t)));
}

Renderer::Renderer(const std::filesystem::path& shader_dir)
    : wireframe_(std::make_unique<ShaderProgram>(shader_dir, "wireframe")),
      normals_(std::make_unique<ShaderProgram>(shader_dir, "normals")),
      shaded_(std::make_unique<ShaderProgram>(shader_dir, "shaded")) {
  const MeshData sphere = make_sphere_mesh(24, 40);
  sphere_.set(sphere);
}

void Renderer::set_scene(const ClothModel& model, const Colliders& colliders, const ClothState& state) {
  // the cloth: vertices now, triangles for the surface, springs by type for the wireframe
  wireframe_indices_ = build_wireframe_indices(model, state);
  drawn_torn_springs_ = state.torn_springs;
  drawn_step_count_ = state.step_count;
  MeshData cloth;
  fill_cloth_vertices(model, state, normals_scratch_, cloth.vertices);
  cloth.triangles = build_triangle_indices(model, state);
  cloth.lines = wireframe_indices_.indices;
  cloth_.set(cloth);

  // colliders: one unit sphere mesh placed per sphere, a square per plane around the cloth
  const Vec3 centre = centroid(state);
  const double size = cloth_size(model);
  planes_.clear();
  for (const Plane& plane : colliders.planes) {
    planes_.push_back(std::make_unique<GpuMesh>());
    planes_.back()->set(make_plane_mesh(plane, centre, 1.5 * size, 12));
  }
  // boxes, capsules and meshes: one world-space mesh each
  shapes_.clear();
  auto add_shape = [this](const MeshData& mesh) {
    shapes_.push_back(std::make_unique<GpuMesh>());
    shapes_.back()->set(mesh);
  };
  // drawn half a cloth thickness inside, where the cloth's mid-surface would rest
  const double inset = 0.5 * model.thickness;
  for (const Box& box : colliders.boxes) add_shape(make_box_mesh(box, inset));
  for (const Capsule& capsule : colliders.capsules) add_shape(make_capsule_mesh(capsule, 40, 12, inset));
  for (const MeshCollider& mesh : colliders.meshes) add_shape(make_collider_mesh(mesh, inset));
  update_colliders(colliders, state.time);
  // a light above, in front of and to the right of the cloth
  light_position_ = centre + size * Vec3(1.0, 2.5, 2.0);
}

void Renderer::update_colliders(const Colliders& colliders, double time) {
  auto pose = [time](const auto& shape) { return shape.motion.pose(motion_centre(shape), time); };
  sphere_models_.clear();
  for (const Sphere& s : colliders.spheres) sphere_models_.push_back(sphere_model_matrix(s, pose(s)));
  plane_models_.clear();
  for (const Plane& p : colliders.planes) plane_models_.push_back(pose_model_matrix(pose(p)));
  shape_models_.clear();  // boxes, capsules, meshes: the order of shapes_
  for (const Box& b : colliders.boxes) shape_models_.push_back(pose_model_matrix(pose(b)));
  for (const Capsule& c : colliders.capsules) shape_models_.push_back(pose_model_matrix(pose(c)));
  for (const MeshCollider& m : colliders.meshes) shape_models_.push_back(pose_model_matrix(pose(m)));
}

void Renderer::update_cloth(const ClothModel& model, const ClothState& state) {
  fill_cloth_vertices(model, state, normals_scratch_, vertex_scratch_);
  cloth_.update_vertices(vertex_scratch_);
  // torn springs only change at a tear or a restart (the step count goes back): the
  // indices are rebuilt then, not every frame
  if (state.torn_springs != drawn_torn_springs_ || state.step_count < drawn_step_count_) {
    wireframe_indices_ = build_wireframe_indices(model, state);
    cloth_.set_indices(build_triangle_indices(model, state), wireframe_indices_.indices);
    drawn_torn_springs_ = state.torn_springs;
  }
  drawn_step_count_ = state.step_count;
}

void Renderer::set_camera(ShaderProgram& program, const OrbitCamera& camera, double aspect) {
  program.use();
  program.set("u_view", to_floats(camera.view_matrix()).data());
  program.set("u_projection", to_floats(camera.projection_matrix(aspect)).data());
  program.set("u_model", identity.data());
}

void Renderer::draw(const OrbitCamera& camera, const SimParams& params, const Appearance& appearance,
                    int framebuffer_width, int framebuffer_height) {
  glViewport(0, 0, framebuffer_width, framebuffer_height);
  glClearColor(background[0], background[1], background[2], 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  glEnable(GL_MULTISAMPLE);
  const double aspect = framebuffer_height > 0 ? double(framebuffer_width) / framebuffer_height : 1.0;

  if (appearance.mode == ShadingMode::wireframe) {
    ShaderProgram& p = *wireframe_;
    set_camera(p, camera, aspect);
    // only the enabled spring types, each in its own colour
    for (int type = 0; type < spring_type_count; ++type) {
      if (!params.spring_type_enabled(type)) continue;
      p.set_vec3("u_color", spring_colors[type][0], spring_colors[type][1], spring_colors[type][2]);
      cloth_.draw_lines(wireframe_indices_.by_type[type]);
    }
    p.set_vec3("u_color", collider_line_color[0], collider_line_color[1], collider_line_color[2]);
    for (std::size_t k = 0; k < planes_.size(); ++k) {
      p.set("u_model", plane_models_[k].data());
      planes_[k]->draw_lines();
    }
    for (std::size_t k = 0; k < shapes_.size(); ++k) {
      p.set("u_model", shape_models_[k].data());
      shapes_[k]->draw_lines();
    }
    for (const auto& model : sphere_models_) {
      p.set("u_model", model.data());
      sphere_.draw_lines();
    }
    return;
  }

  ShaderProgram& p = appearance.mode == ShadingMode::normals ? *normals_ : *shaded_;
  set_camera(p, camera, aspect);
  const Vec3 eye = camera.position();
  p.set_vec3("u_eye_position", float(eye.x()), float(eye.y()), float(eye.z()));
  p.set_vec3("u_light_position", float(light_position_.x()), float(light_position_.y()),
             float(light_position_.z()));
  p.set_float("u_shininess", 32.0f);
  const auto& c = appearance.cloth_color;
  p.set_vec3("u_color", c[0], c[1], c[2]);
  cloth_.draw_triangles();

  p.set_vec3("u_color", collider_color[0], collider_color[1], collider_color[2]);
  p.set_float("u_shininess", 64.0f);
  for (const auto& model : sphere_models_) {
    p.set("u_model", model.data());
    sphere_.draw_triangles();
  }
  // planes and shapes pushed back in depth: the cloth rests only 0.1 mm above them
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 1.0f);
  for (std::size_t k = 0; k < planes_.size(); ++k) {
    p.set("u_model", plane_models_[k].data());
    planes_[k]->draw_triangles();
  }
  for (std::size_t k = 0; k < shapes_.size(); ++k) {
    p.set("u_model", shape_models_[k].data());
    shapes_[k]->draw_triangles();
  }
  glDisable(GL_POLYGON_OFFSET_FILL);
}

}  // namespace clothsim
