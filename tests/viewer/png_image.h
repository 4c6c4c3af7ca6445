#pragma once
// A decoded PNG (RGB) and the pixel checks the window tests make.
#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

struct PngImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // row-major, top row first

  // Throws std::runtime_error when the file is missing or not an image.
  static PngImage load(const std::filesystem::path& path);
  std::array<int, 3> at(int x, int y) const;
  // The most common colour (the background, in these screenshots).
  std::array<int, 3> dominant_color() const;
};

// Fraction of pixels farther than `tolerance` (in any channel) from `color`.
double fraction_unlike(const PngImage& image, std::array<int, 3> color, int tolerance);
// Fraction of pixels of `a` and `b` (same size) that differ by more than `tolerance`.
double fraction_different(const PngImage& a, const PngImage& b, int tolerance);
// Fraction of pixels whose channel `channel` exceeds both others by `margin`.
double fraction_dominated_by(const PngImage& image, int channel, int margin);
// Fraction of pixels whose largest and smallest channel differ by more than `spread`.
double fraction_saturated(const PngImage& image, int spread);
// Number of distinct colours.
std::size_t distinct_colors(const PngImage& image);
