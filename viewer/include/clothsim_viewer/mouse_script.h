#pragma once
// Scripted mouse input for --mouse: "FRAME:ACTION:X:Y,..." where FRAME is the
// displayed frame (0-based) at whose start it happens, after that frame's
// --keys, and X, Y a window pixel (origin top left). Actions, as the controls
// (docs/viewer.md): grab = shift + left press (the cloth vertex or collider
// under X, Y), move = the cursor moves to X, Y, release = the left button goes
// up (no X:Y), pin = shift + right click (pins or frees the vertex under X, Y),
// orbit = a plain left press at X, Y (the moves after it turn the camera).
#include <cstddef>
#include <string_view>
#include <vector>

#include "clothsim/errors.h"

namespace clothsim {

enum class MouseAction { grab, move, release, pin, orbit };

struct ScriptedMouse {
  long frame = 0;
  MouseAction action = MouseAction::move;
  double x = 0, y = 0;  // window pixels
  bool operator==(const ScriptedMouse&) const = default;
};

class MouseScriptError : public Error {
 public:
  using Error::Error;
};

// Parses a script, sorted by frame (stable). Throws MouseScriptError naming the item.
std::vector<ScriptedMouse> parse_mouse_script(std::string_view script);

}  // namespace clothsim
