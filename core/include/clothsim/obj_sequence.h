#pragma once
// An OBJ sequence export: frame_000000.obj for the state it starts from, then
// every K-th simulated frame after it, each written atomically (write_obj).
// Shared by the headless runner (--export-obj DIR --every K) and the viewer
// (the same flags, or the panel's Export OBJ button).
#include <filesystem>

#include "clothsim/cloth_model.h"
#include "clothsim/cloth_state.h"

namespace clothsim {

class ObjSequence {
 public:
  // Prepares `dir` (an existing non-empty one needs `force`) and writes `state`
  // as frame 0. Throws ExportError (the path and the reason), or Error when every < 1.
  ObjSequence(std::filesystem::path dir, long every, bool force, const ClothModel& model, const ClothState& state);

  // Call after each simulated frame: frame N is written when N is a multiple of
  // `every`. Returns whether a file was written; throws ExportError.
  bool after_frame(const ClothModel& model, const ClothState& state);

  const std::filesystem::path& dir() const { return dir_; }
  long frames() const { return frame_; }         // simulated frames since the start
  long files_written() const { return files_; }

 private:
  std::filesystem::path dir_;
  long every_ = 1;
  long frame_ = 0;
  long files_ = 0;
};

}  // namespace clothsim
