#include "clothsim/obj_sequence.h"

#include "clothsim/atomic_file.h"
#include "clothsim/errors.h"
#include "clothsim/obj_export.h"

namespace clothsim {

ObjSequence::ObjSequence(std::filesystem::path dir, long every, bool force, const ClothModel& model,
                         const ClothState& state)
    : dir_(std::move(dir)), every_(every) {
  if (every_ < 1) throw Error("--every must be >= 1");
  prepare_output_directory(dir_, force);
  write_obj(obj_frame_path(dir_, 0), model, state);
  files_ = 1;
}

bool ObjSequence::after_frame(const ClothModel& model, const ClothState& state) {
  ++frame_;
  if (frame_ % every_ != 0) return false;
  write_obj(obj_frame_path(dir_, frame_), model, state);
  ++files_;
  return true;
}

}  // namespace clothsim
