#include "clothsim_viewer/key_script.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <string>
#include <utility>

namespace clothsim {
namespace {

struct NamedAction {
  std::string_view name;
  ViewerAction action;
};

// The first name of each action is the one action_name() gives.
constexpr std::array<NamedAction, 32> names = {{
    {"P", ViewerAction::toggle_pause},
    {"N", ViewerAction::step_one_frame},
    {"R", ViewerAction::restart},
    {"ESC", ViewerAction::quit},
    {"ESCAPE", ViewerAction::quit},
    {"SPACE", ViewerAction::reset_camera},
    {"S", ViewerAction::screenshot},
    {"1", ViewerAction::mode_wireframe},
    {"2", ViewerAction::mode_normals},
    {"3", ViewerAction::mode_shaded},
    {"4", ViewerAction::mode_textured},
    {"5", ViewerAction::mode_bump},
    {"6", ViewerAction::mode_displacement},
    {"7", ViewerAction::mode_mirror},
    {"O", ViewerAction::toggle_shadows},
    {"E", ViewerAction::toggle_obj_export},
    {"V", ViewerAction::toggle_recording},
    {"H", ViewerAction::toggle_panel},
    {"PANEL", ViewerAction::toggle_panel},
    {"STRUCTURAL", ViewerAction::toggle_structural},
    {"SHEARING", ViewerAction::toggle_shearing},
    {"BENDING", ViewerAction::toggle_bending},
    {"SELFCOLLISION", ViewerAction::toggle_self_collision},
    {"STATE", ViewerAction::print_state},
    {"QUIT", ViewerAction::quit},
    {"LEFT", ViewerAction::history_back},
    {"RIGHT", ViewerAction::history_forward},
    {"-", ViewerAction::slower},
    {"SLOWER", ViewerAction::slower},
    {"=", ViewerAction::faster},
    {"FASTER", ViewerAction::faster},
    {"VIEW", ViewerAction::print_view},
}};

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

std::string known_names() {
  std::string out;
  for (const NamedAction& n : names) out += (out.empty() ? "" : " ") + std::string(n.name);
  return out;
}

}  // namespace

std::string_view action_name(ViewerAction action) {
  for (const NamedAction& n : names)
    if (n.action == action) return n.name;
  return "?";
}

std::optional<ViewerAction> action_from_name(std::string_view name) {
  const std::string key = upper(trim(name));
  for (const NamedAction& n : names)
    if (n.name == key) return n.action;
  return std::nullopt;
}

std::vector<ScriptedKey> parse_key_script(std::string_view script) {
  std::vector<ScriptedKey> keys;
  if (trim(script).empty()) return keys;
  std::size_t start = 0;
  while (start <= script.size()) {
    const std::size_t comma = std::min(script.find(',', start), script.size());
    const std::string_view item = trim(script.substr(start, comma - start));
    const std::string quoted = "--keys item '" + std::string(item) + "'";
    const std::size_t colon = item.find(':');
    if (colon == std::string_view::npos)
      throw KeyScriptError(quoted + ": expected FRAME:KEY, e.g. 10:P");
    const std::string_view frame_text = trim(item.substr(0, colon));
    long frame = -1;
    const auto [end, ec] = std::from_chars(frame_text.data(), frame_text.data() + frame_text.size(), frame);
    if (frame_text.empty() || ec != std::errc() || end != frame_text.data() + frame_text.size() || frame < 0)
      throw KeyScriptError(quoted + ": the frame must be an integer >= 0");
    const std::optional<ViewerAction> action = action_from_name(item.substr(colon + 1));
    if (!action) throw KeyScriptError(quoted + ": unknown key; known keys: " + known_names());
    keys.push_back({frame, *action});
    start = comma + 1;
  }
  std::stable_sort(keys.begin(), keys.end(),
                   [](const ScriptedKey& a, const ScriptedKey& b) { return a.frame < b.frame; });
  return keys;
}

std::vector<ViewerAction> KeyScript::take(long frame) {
  std::vector<ViewerAction> out;
  while (next_ < keys_.size() && keys_[next_].frame <= frame) out.push_back(keys_[next_++].action);
  return out;
}

}  // namespace clothsim
