#include "clothsim_viewer/mouse_script.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>

namespace clothsim {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t at = s.find(sep, start);
    parts.push_back(trim(s.substr(start, at == std::string_view::npos ? std::string_view::npos : at - start)));
    if (at == std::string_view::npos) return parts;
    start = at + 1;
  }
}

bool parse_number(std::string_view text, double& out) {
  const std::string s(text);
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return !s.empty() && end == s.c_str() + s.size() && std::isfinite(out);
}

}  // namespace

std::vector<ScriptedMouse> parse_mouse_script(std::string_view script) {
  std::vector<ScriptedMouse> events;
  if (trim(script).empty()) return events;
  for (std::string_view item : split(script, ',')) {
    const std::string quoted = "--mouse item '" + std::string(item) + "'";
    const std::vector<std::string_view> f = split(item, ':');
    if (f.size() < 2) throw MouseScriptError(quoted + ": expected FRAME:ACTION:X:Y, e.g. 10:grab:512:400");
    ScriptedMouse e;
    const auto [end, ec] = std::from_chars(f[0].data(), f[0].data() + f[0].size(), e.frame);
    if (f[0].empty() || ec != std::errc() || end != f[0].data() + f[0].size() || e.frame < 0)
      throw MouseScriptError(quoted + ": the frame must be an integer >= 0");
    std::string name(f[1]);
    for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (name == "grab") e.action = MouseAction::grab;
    else if (name == "move") e.action = MouseAction::move;
    else if (name == "release") e.action = MouseAction::release;
    else if (name == "pin") e.action = MouseAction::pin;
    else if (name == "orbit")
      e.action = MouseAction::orbit;
    else
      throw MouseScriptError(quoted + ": unknown action; known actions: grab move release pin orbit");
    const std::size_t want = e.action == MouseAction::release ? 2 : 4;
    if (f.size() != want)
      throw MouseScriptError(quoted + (want == 2 ? ": release takes no position" : ": expected FRAME:ACTION:X:Y"));
    if (want == 4 && (!parse_number(f[2], e.x) || !parse_number(f[3], e.y)))
      throw MouseScriptError(quoted + ": X and Y must be numbers (window pixels)");
    events.push_back(e);
  }
  std::stable_sort(events.begin(), events.end(),
                   [](const ScriptedMouse& a, const ScriptedMouse& b) { return a.frame < b.frame; });
  return events;
}

}  // namespace clothsim
