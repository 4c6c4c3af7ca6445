#pragma once
// OpenGL textures read from PNG files (stb_image): a repeating 2D texture with
// mipmaps, and a cube map from six faces.
#include <array>
#include <filesystem>

#include "gl.h"

namespace clothsim {

class Texture {
 public:
  // A 2D texture with `channels` (1: grey, 3: RGB) channels, repeating, mipmapped.
  // Throws clothsim::Error naming the file and stb_image's reason.
  static Texture load_2d(const std::filesystem::path& png, int channels);
  // A cube map from the faces +x, -x, +y, -y, +z, -z (RGB, square, one size).
  static Texture load_cube(const std::array<std::filesystem::path, 6>& faces);

  Texture() = default;
  ~Texture();
  Texture(Texture&& other) noexcept : id_(other.id_), target_(other.target_) { other.id_ = 0; }
  Texture& operator=(Texture&& other) noexcept;
  Texture(const Texture&) = delete;
  Texture& operator=(const Texture&) = delete;

  void bind(int unit) const;

 private:
  GLuint id_ = 0;
  GLenum target_ = GL_TEXTURE_2D;
};

}  // namespace clothsim
