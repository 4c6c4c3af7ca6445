#include "png_image.h"

#include <stb_image.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <set>
#include <stdexcept>

PngImage PngImage::load(const std::filesystem::path& path) {
  int w = 0, h = 0, channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 3);
  if (!data) throw std::runtime_error("cannot read image " + path.string());
  PngImage img;
  img.width = w;
  img.height = h;
  img.rgb.assign(data, data + std::size_t(w) * h * 3);
  stbi_image_free(data);
  return img;
}

std::array<int, 3> PngImage::at(int x, int y) const {
  const std::uint8_t* p = &rgb[(std::size_t(y) * width + x) * 3];
  return {p[0], p[1], p[2]};
}

std::array<int, 3> PngImage::dominant_color() const {
  std::map<std::uint32_t, std::size_t> counts;
  for (std::size_t i = 0; i + 2 < rgb.size(); i += 3) ++counts[(rgb[i] << 16) | (rgb[i + 1] << 8) | rgb[i + 2]];
  std::uint32_t best = 0;
  std::size_t best_count = 0;
  for (auto [c, n] : counts)
    if (n > best_count) best = c, best_count = n;
  return {int(best >> 16), int((best >> 8) & 255), int(best & 255)};
}

double fraction_unlike(const PngImage& image, std::array<int, 3> color, int tolerance) {
  std::size_t n = 0;
  for (std::size_t i = 0; i + 2 < image.rgb.size(); i += 3)
    for (int c = 0; c < 3; ++c)
      if (std::abs(image.rgb[i + c] - color[c]) > tolerance) {
        ++n;
        break;
      }
  return double(n) / (double(image.width) * image.height);
}

double fraction_different(const PngImage& a, const PngImage& b, int tolerance) {
  if (a.width != b.width || a.height != b.height) return 1.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i + 2 < a.rgb.size(); i += 3)
    for (int c = 0; c < 3; ++c)
      if (std::abs(a.rgb[i + c] - b.rgb[i + c]) > tolerance) {
        ++n;
        break;
      }
  return double(n) / (double(a.width) * a.height);
}

double fraction_dominated_by(const PngImage& image, int channel, int margin) {
  std::size_t n = 0;
  for (std::size_t i = 0; i + 2 < image.rgb.size(); i += 3) {
    const int v = image.rgb[i + channel];
    const int o1 = image.rgb[i + (channel + 1) % 3], o2 = image.rgb[i + (channel + 2) % 3];
    if (v > o1 + margin && v > o2 + margin) ++n;
  }
  return double(n) / (double(image.width) * image.height);
}

std::size_t distinct_colors(const PngImage& image) {
  std::set<std::uint32_t> colors;
  for (std::size_t i = 0; i + 2 < image.rgb.size(); i += 3)
    colors.insert((image.rgb[i] << 16) | (image.rgb[i + 1] << 8) | image.rgb[i + 2]);
  return colors.size();
}

double fraction_saturated(const PngImage& image, int spread) {
  std::size_t n = 0;
  for (std::size_t i = 0; i + 2 < image.rgb.size(); i += 3) {
    const int hi = std::max({image.rgb[i], image.rgb[i + 1], image.rgb[i + 2]});
    const int lo = std::min({image.rgb[i], image.rgb[i + 1], image.rgb[i + 2]});
    if (hi - lo > spread) ++n;
  }
  return double(n) / (double(image.width) * image.height);
}
