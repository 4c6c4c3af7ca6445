// make_textures DIR: writes the viewer's textures into DIR (the build runs it
// next to the copied shaders/): fabric_albedo.png, fabric_height.png and the
// cube map sky_px.png ... sky_nz.png. See docs/shading.md.
#include <stb_image_write.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "texture_patterns.h"

namespace {

bool write(const std::filesystem::path& path, const clothsim::textures::Image& img) {
  // through a temporary renamed when complete, so a build never leaves half a PNG
  const std::filesystem::path tmp = path.string() + ".tmp";
  if (!stbi_write_png(tmp.c_str(), img.width, img.height, img.channels, img.pixels.data(),
                      img.width * img.channels)) {
    std::fprintf(stderr, "make_textures: cannot write %s\n", tmp.c_str());
    return false;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) std::fprintf(stderr, "make_textures: cannot rename %s: %s\n", tmp.c_str(), ec.message().c_str());
  return !ec;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_textures DIR\n");
    return 2;
  }
  namespace tx = clothsim::textures;
  const std::filesystem::path dir = argv[1];
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  bool ok = write(dir / "fabric_albedo.png", tx::fabric_albedo(256));
  ok = write(dir / "fabric_height.png", tx::fabric_height(256)) && ok;
  for (int face = 0; face < 6; ++face)
    ok = write(dir / ("sky_" + std::string(tx::cube_face_names[face]) + ".png"), tx::sky_face(face, 128)) && ok;
  return ok ? 0 : 1;
}
