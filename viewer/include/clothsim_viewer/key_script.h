#pragma once
// Scripted key presses for --keys: "FRAME:KEY,FRAME:KEY,..." where FRAME is the
// 0-based index of the displayed frame at whose start the key is pressed, and
// KEY an action name (viewer_action.h). Presses at one frame run in the order
// written. Whitespace around items is ignored; an empty script has no presses.
#include <cstddef>
#include <string_view>
#include <vector>

#include "clothsim/errors.h"
#include "clothsim_viewer/viewer_action.h"

namespace clothsim {

struct ScriptedKey {
  long frame = 0;
  ViewerAction action = ViewerAction::toggle_pause;
  bool operator==(const ScriptedKey&) const = default;
};

// A script that cannot be parsed; what() names the item and what was expected.
class KeyScriptError : public Error {
 public:
  using Error::Error;
};

// Parses a script, sorted by frame (stable: same-frame presses keep their order).
std::vector<ScriptedKey> parse_key_script(std::string_view script);

// Hands out the presses of each frame in turn.
class KeyScript {
 public:
  explicit KeyScript(std::vector<ScriptedKey> keys) : keys_(std::move(keys)) {}
  // The actions scripted for `frame`; frames must be asked in increasing order.
  std::vector<ViewerAction> take(long frame);
  bool done() const { return next_ >= keys_.size(); }
  // Presses not handed out yet (e.g. beyond the last frame run).
  std::size_t remaining() const { return keys_.size() - next_; }

 private:
  std::vector<ScriptedKey> keys_;
  std::size_t next_ = 0;
};

}  // namespace clothsim
