#pragma once
// A scene made ready to step, frame by frame, as the headless runner steps it
// (the same bits for the same scene and thread count): what the Python module
// drives, and the shortest way to embed the library.
#include <memory>
#include <string>
#include <vector>

#include "clothsim/cloth_model.h"
#include "clothsim/cloth_state.h"
#include "clothsim/colliders.h"
#include "clothsim/scene.h"
#include "clothsim/step.h"

namespace clothsim {

enum class ColliderKind { sphere, plane, box, capsule, mesh };

// "sphere", "plane", "box", "capsule", "mesh"; parse_collider_kind throws Error on another name.
const char* collider_kind_name(ColliderKind kind);
ColliderKind parse_collider_kind(const std::string& name);

class Simulation {
 public:
  // Builds the scene's cloth; threads as StepOptions::threads (0: the
  // stepper's choice). Throws ParamError on parameters out of range.
  explicit Simulation(Scene scene, int threads = 0);

  // Steps `frames` frames of params().simulation_steps steps each, checking
  // the cloth after each frame as the headless runner does; stops at the
  // first unstable frame and returns what was found (unstable = false when all went well).
  Instability run(long frames);

  // Back to the scene's initial state, pins and collider placement; the
  // parameters stay as set.
  void reset();

  const Scene& scene() const { return scene_; }
  const ClothModel& model() const { return model_; }
  const ClothState& state() const { return state_; }
  const Colliders& colliders() const { return colliders_; }
  const SimParams& params() const { return params_; }
  // Validates first: throws ParamError and keeps the old ones on a bad value.
  void set_params(const SimParams& params);
  int threads() const { return options_.threads; }
  long frames() const { return frames_; }  // simulated since the start or reset()

  // Pins or frees mass i between frames (the viewer's click). Throws Error when i is out of range.
  void set_pinned(int i, bool pin);

  // Moves collider `index` of `kind` by `pose` about its centre
  // (motion_centre: colliders.h): rotation about the centre, then translation.
  // A jump between frames, not a motion over a step. Meshes keep their place
  // (Error). Throws Error when index is out of range.
  void move_collider(ColliderKind kind, int index, const RigidPose& pose);
  int collider_count(ColliderKind kind) const;

 private:
  Scene scene_;          // as loaded
  Colliders colliders_;  // where they are now
  SimParams params_;
  ClothModel model_;
  ClothState state_;
  std::unique_ptr<StepWorkspace> workspace_;
  StepOptions options_;
  long frames_ = 0;
};

}  // namespace clothsim
