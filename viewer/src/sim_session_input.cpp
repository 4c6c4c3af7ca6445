// The mouse's edits to the session between frames: pins, a held mass, dragged
// colliders. None of them runs inside a step.
#include <stdexcept>

#include "clothsim_viewer/sim_session.h"

namespace clothsim {

void SimSession::set_pinned(int i, bool pin) {
  if (grabbed_ && *grabbed_ == i) {
    grabbed_was_pinned_ = pin;  // applies on release
    return;
  }
  model_.set_pinned(i, pin);
}

void SimSession::grab(int i, const Vec3& target) {
  release();
  grabbed_ = i;
  grabbed_was_pinned_ = model_.pinned.at(i) != 0;
  model_.set_pinned(i, true);  // the step leaves it where we put it
  grab_target_ = target;
  grab_step_ = Vec3::Zero();
}

void SimSession::set_grab_target(const Vec3& target) { grab_target_ = target; }

void SimSession::release() {
  if (!grabbed_) return;
  const int i = *grabbed_;
  model_.set_pinned(i, grabbed_was_pinned_);
  // Verlet's velocity is position - last: let go, it keeps the pull's speed
  const Vec3 last = state_.get(i) - grab_step_;
  for (int axis = 0; axis < 3; ++axis) state_.last_position[axis][i] = last[axis];
  grabbed_.reset();
}

void SimSession::hold_grabbed(int step, int steps) {
  // a straight line over the frame: the springs see a smooth pull, not a jump
  const double f = double(step + 1) / steps;
  state_.set(*grabbed_, grab_from_ + f * (grab_target_ - grab_from_));
  grab_step_ = (grab_target_ - grab_from_) / steps;
}

Motion& SimSession::motion_of(const ColliderRef& ref) {
  Colliders& c = scene_.colliders;
  switch (ref.kind) {
    case ColliderKind::sphere: return c.spheres.at(ref.index).motion;
    case ColliderKind::plane: return c.planes.at(ref.index).motion;
    case ColliderKind::box: return c.boxes.at(ref.index).motion;
    case ColliderKind::capsule: return c.capsules.at(ref.index).motion;
    case ColliderKind::mesh: return c.meshes.at(ref.index).motion;
  }
  throw std::logic_error("unknown collider kind");
}

void SimSession::move_collider(const ColliderRef& ref, const Vec3& delta, bool at_once) {
  // the drag is the motion's ramp, so the pose stays a pure function of time
  Motion& m = motion_of(ref);
  const double now = state_.time;
  if (at_once) {
    m.ramp_from = m.ramp_to = m.ramp_offset(now) + delta;
    m.ramp_start = m.ramp_end = now;
  } else if (m.ramp_start == now && m.ramp_end > now) {
    m.ramp_to += delta;  // another move before this frame ran
  } else {
    m.ramp_from = m.ramp_offset(now);
    m.ramp_to = m.ramp_from + delta;
    m.ramp_start = now;
    m.ramp_end = now + scene_.params.simulation_steps * scene_.params.dt();
  }
}

Vec3 SimSession::collider_centre(const ColliderRef& ref) const {
  const Colliders& c = scene_.colliders;
  auto centre = [&](const auto& shape) -> Vec3 { return motion_centre(shape) + shape.motion.offset(state_.time); };
  switch (ref.kind) {
    case ColliderKind::sphere: return centre(c.spheres.at(ref.index));
    case ColliderKind::plane: return centre(c.planes.at(ref.index));
    case ColliderKind::box: return centre(c.boxes.at(ref.index));
    case ColliderKind::capsule: return centre(c.capsules.at(ref.index));
    case ColliderKind::mesh: return centre(c.meshes.at(ref.index));
  }
  throw std::logic_error("unknown collider kind");
}

}  // namespace clothsim
