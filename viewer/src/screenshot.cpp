#include "screenshot.h"

#include <stb_image_write.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <vector>

#include "clothsim/errors.h"
#include "gl.h"

namespace clothsim {

void save_screenshot(const std::filesystem::path& path, int width, int height) {
  if (width <= 0 || height <= 0) throw ExportError("cannot save a screenshot of an empty window");
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  // RGBA: the one format GLES 3 (WebGL 2) always reads back
  std::vector<unsigned char> pixels(std::size_t(width) * height * 4), flipped(row * height);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  // GL's first row is the bottom one; PNG's is the top one
  for (int y = 0; y < height; ++y) {
    const unsigned char* from = pixels.data() + std::size_t(width) * 4 * (height - 1 - y);
    unsigned char* to = flipped.data() + row * y;
    for (int x = 0; x < width; ++x) std::copy_n(from + 4 * x, 3, to + 3 * x);
  }
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  if (!stbi_write_png(path.c_str(), width, height, 3, flipped.data(), static_cast<int>(row)))
    throw ExportError("cannot write screenshot " + path.string());
}

std::string timestamped_name(const std::string& prefix) {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  const long ms = static_cast<long>(
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000);
  std::tm local{};
  localtime_r(&t, &local);
  char stamp[64];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
  char base[96];
  std::snprintf(base, sizeof base, "%s-%s-%03ld", prefix.c_str(), stamp, ms);
  return base;
}

std::filesystem::path timestamped_screenshot_path(const std::filesystem::path& dir) {
  const std::string base = timestamped_name("clothsim");
  std::filesystem::path path = dir / (std::string(base) + ".png");
  for (int k = 2; std::filesystem::exists(path); ++k) path = dir / (std::string(base) + "-" + std::to_string(k) + ".png");
  return path;
}

}  // namespace clothsim
