#include "clothsim/simulation.h"

#include <utility>

#include "clothsim/errors.h"

namespace clothsim {
namespace {

template <class Shape>
void move_about_centre(std::vector<Shape>& shapes, int index, const RigidPose& pose) {
  Shape& s = shapes[static_cast<std::size_t>(index)];
  const Vec3 c = motion_centre(s);
  // x -> R (x - c) + c + t
  s = posed(s, RigidPose{pose.rotation, c + pose.translation - pose.rotation * c});
}

}  // namespace

const char* collider_kind_name(ColliderKind kind) {
  switch (kind) {
    case ColliderKind::sphere:
      return "sphere";
    case ColliderKind::plane:
      return "plane";
    case ColliderKind::box:
      return "box";
    case ColliderKind::capsule:
      return "capsule";
    case ColliderKind::mesh:
      return "mesh";
  }
  return "?";
}

ColliderKind parse_collider_kind(const std::string& name) {
  for (ColliderKind k : {ColliderKind::sphere, ColliderKind::plane, ColliderKind::box, ColliderKind::capsule,
                         ColliderKind::mesh})
    if (name == collider_kind_name(k)) return k;
  throw Error("unknown collider kind '" + name + "' (expected sphere, plane, box, capsule or mesh)");
}

Simulation::Simulation(Scene scene, int threads) : scene_(std::move(scene)) {
  scene_.params.validate();
  if (threads < 0) throw ParamError("threads must be >= 0 (0: the stepper's choice)");
  params_ = scene_.params;
  colliders_ = scene_.colliders;
  model_ = build_cloth_model(scene_.cloth);
  state_ = model_.initial_state();
  workspace_ = std::make_unique<StepWorkspace>(model_, params_.solver);
  options_.threads = threads;
}

Instability Simulation::run(long frames) {
  if (frames < 0) throw Error("frames must be >= 0");
  // the headless runner's loop (cli/headless_runner.cpp): a frame's steps one by one, then the check
  for (long f = 0; f < frames; ++f) {
    for (int s = 0; s < params_.simulation_steps; ++s) step(model_, colliders_, params_, state_, *workspace_, options_);
    ++frames_;
    const Instability instability = check_stability(model_, state_);
    if (instability.unstable) return instability;
  }
  return {};
}

void Simulation::reset() {
  for (int i = 0; i < model_.particle_count; ++i) model_.set_pinned(i, false);
  for (const auto& [x, y] : scene_.cloth.pinned) model_.set_pinned(model_.index(x, y), true);
  colliders_ = scene_.colliders;
  state_ = model_.initial_state();
  workspace_->profile.reset();
  frames_ = 0;
}

void Simulation::set_params(const SimParams& params) {
  params.validate();
  params_ = params;
}

void Simulation::set_pinned(int i, bool pin) {
  if (i < 0 || i >= model_.particle_count)
    throw Error("mass " + std::to_string(i) + " is out of range (the cloth has " +
                std::to_string(model_.particle_count) + " masses)");
  model_.set_pinned(i, pin);
}

int Simulation::collider_count(ColliderKind kind) const {
  switch (kind) {
    case ColliderKind::sphere:
      return static_cast<int>(colliders_.spheres.size());
    case ColliderKind::plane:
      return static_cast<int>(colliders_.planes.size());
    case ColliderKind::box:
      return static_cast<int>(colliders_.boxes.size());
    case ColliderKind::capsule:
      return static_cast<int>(colliders_.capsules.size());
    case ColliderKind::mesh:
      return static_cast<int>(colliders_.meshes.size());
  }
  return 0;
}

void Simulation::move_collider(ColliderKind kind, int index, const RigidPose& pose) {
  const int count = collider_count(kind);
  if (index < 0 || index >= count)
    throw Error(std::string(collider_kind_name(kind)) + " " + std::to_string(index) +
                " is out of range (the scene has " + std::to_string(count) + ")");
  switch (kind) {
    case ColliderKind::sphere:
      move_about_centre(colliders_.spheres, index, pose);
      break;
    case ColliderKind::plane:
      move_about_centre(colliders_.planes, index, pose);
      break;
    case ColliderKind::box:
      move_about_centre(colliders_.boxes, index, pose);
      break;
    case ColliderKind::capsule:
      move_about_centre(colliders_.capsules, index, pose);
      break;
    case ColliderKind::mesh:
      throw Error("a mesh collider cannot be moved (its bounding volume tree is built in place)");
  }
}

}  // namespace clothsim
