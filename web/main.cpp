// The page's entry point (index.html): the desktop viewer with its options
// taken from the page's address, ?scene=NAME&solver=verlet|xpbd&speed=X, and
// its data (scene/, shaders/, textures/) preloaded under /clothsim.
#include <emscripten.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "clothsim/errors.h"
#include "clothsim_viewer/viewer.h"

namespace {

// "?a=1&b=x" as a map; values are not percent-decoded (scene names are plain).
std::map<std::string, std::string> query_parameters() {
  char* search = emscripten_run_script_string("window.location.search");
  std::string text = search ? search : "";
  std::map<std::string, std::string> out;
  if (!text.empty() && text[0] == '?') text.erase(0, 1);
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t amp = std::min(text.find('&', start), text.size());
    const std::string item = text.substr(start, amp - start);
    const std::size_t eq = item.find('=');
    if (eq != std::string::npos) out[item.substr(0, eq)] = item.substr(eq + 1);
    start = amp + 1;
  }
  return out;
}

// index.html's status line
// clang-format off
EM_JS(void, js_show_error, (const char* message), {
  if (window.clothsim_error) window.clothsim_error(UTF8ToString(message));
});
// clang-format on

void show_error(const std::string& message) {
  std::fprintf(stderr, "clothsim: %s\n", message.c_str());
  js_show_error(message.c_str());
}

}  // namespace

int main() {
  static clothsim::ViewerOptions options;  // the page's frames use them after main returns
  options.data_dir = "/clothsim";
  options.threads = 1;  // no threads in the page (docs/web.md)
  const auto query = query_parameters();
  const auto get = [&](const char* key) {
    const auto it = query.find(key);
    return it == query.end() ? std::string() : it->second;
  };
  const std::string scene = get("scene").empty() ? "pinned2" : get("scene");
  if (scene.find('/') != std::string::npos || scene.find("..") != std::string::npos) {
    show_error("the address's scene=" + scene + " is not a shipped scene's name (pinned2, sphere, ...)");
    return 2;
  }
  options.scene_path = options.data_dir / "scene" / (scene + ".json");
  if (const std::string solver = get("solver"); !solver.empty()) {
    options.solver = clothsim::solver_from_name(solver);
    if (!options.solver) {
      show_error("the address's solver=" + solver + " is neither verlet nor xpbd");
      return 2;
    }
  }
  if (const std::string speed = get("speed"); !speed.empty()) {
    char* end = nullptr;
    options.speed = std::strtod(speed.c_str(), &end);
    if (end == speed.c_str() || *end != '\0' || !(options.speed > 0)) {
      show_error("the address's speed=" + speed + " is not a number > 0");
      return 2;
    }
  }
  try {
    return clothsim::run_viewer(options);  // the frames run after main returns
  } catch (const clothsim::Error& e) {
    show_error(e.what());
    return 2;
  }
}
