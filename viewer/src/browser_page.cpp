#include "browser_page.h"

#include <algorithm>
#include <vector>

#ifdef __EMSCRIPTEN__
#include <emscripten.h>
#endif

namespace clothsim {

#ifdef __EMSCRIPTEN__

// clang-format off
EM_JS(void, js_publish_status, (double frames, double simulated, double wall, double rtf, double capacity,
                                double fps, const char* scene, const char* solver), {
  const status = {
    displayed_frames: frames, simulated_seconds: simulated, wall_seconds: wall, realtime_factor: rtf,
    step_capacity: capacity, fps: fps, scene: UTF8ToString(scene), solver: UTF8ToString(solver)
  };
  window.clothsim_status = status;
  // the title changes a few times a second, not every frame
  if (frames % 15 == 0)
    document.title = "clothsim " + status.scene + " " + status.solver + " rtf=" + rtf.toFixed(3) +
                     " capacity=" + capacity.toFixed(3);
});

EM_JS(void, js_offer_download, (const char* file), {
  const path = UTF8ToString(file);
  const link = document.createElement("a");
  link.href = URL.createObjectURL(new Blob([FS.readFile(path)]));
  link.download = path.substring(path.lastIndexOf("/") + 1);
  document.body.appendChild(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(link.href), 10000);
});
// clang-format on

void publish_page_status(const PageStatus& s) {
  js_publish_status(double(s.displayed_frames), s.simulated_seconds, s.wall_seconds, s.realtime_factor,
                    s.step_capacity, s.fps, s.scene.c_str(), s.solver.c_str());
}

void offer_download(const std::filesystem::path& file) { js_offer_download(file.c_str()); }

void offer_downloads_in(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec))
    if (entry.is_regular_file()) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const auto& file : files) offer_download(file);
}

#else

void publish_page_status(const PageStatus&) {}
void offer_download(const std::filesystem::path&) {}
void offer_downloads_in(const std::filesystem::path&) {}

#endif

}  // namespace clothsim
