#pragma once
// What the viewer tells the web page it runs in (the browser build,
// docs/web.md); on the desktop these do nothing.
#include <filesystem>
#include <string>

namespace clothsim {

// The numbers the page shows and a test reads (window.clothsim_status and the
// document title), published once per displayed frame.
struct PageStatus {
  long displayed_frames = 0;
  double simulated_seconds = 0;  // since the page started (restarts and new scenes included)
  double wall_seconds = 0;       // since the page started
  double realtime_factor = 0;    // the stats line's: simulated / wall seconds over the last half second
  // simulated seconds per wall second spent stepping: what the page could reach unpaced
  double step_capacity = 0;
  double fps = 0;
  std::string scene;   // the file's name
  std::string solver;  // "verlet" or "xpbd"
};

void publish_page_status(const PageStatus& status);

// Hands a file written to the in-memory file system to the browser as a
// download (screenshots, OBJ frames, recordings).
void offer_download(const std::filesystem::path& file);
// Every regular file in `dir`, in name order.
void offer_downloads_in(const std::filesystem::path& dir);

}  // namespace clothsim
