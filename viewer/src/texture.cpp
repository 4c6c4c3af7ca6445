#include "texture.h"

#include <stb_image.h>

#include <memory>

#include "clothsim/errors.h"

namespace clothsim {
namespace {

struct Pixels {
  int width = 0, height = 0;
  std::unique_ptr<unsigned char, void (*)(void*)> data{nullptr, stbi_image_free};
};

Pixels read_png(const std::filesystem::path& path, int channels) {
  Pixels p;
  int file_channels = 0;
  p.data.reset(stbi_load(path.c_str(), &p.width, &p.height, &file_channels, channels));
  if (!p.data) throw Error("cannot read texture " + path.string() + ": " + stbi_failure_reason());
  return p;
}

GLenum format_of(int channels) { return channels == 1 ? GL_RED : GL_RGB; }
GLint internal_format_of(int channels) { return channels == 1 ? GL_R8 : GL_RGB8; }

}  // namespace

Texture::~Texture() {
  if (id_) glDeleteTextures(1, &id_);
}

Texture& Texture::operator=(Texture&& other) noexcept {
  if (this != &other) {
    if (id_) glDeleteTextures(1, &id_);
    id_ = other.id_;
    target_ = other.target_;
    other.id_ = 0;
  }
  return *this;
}

void Texture::bind(int unit) const {
  glActiveTexture(GL_TEXTURE0 + unit);
  glBindTexture(target_, id_);
}

Texture Texture::load_2d(const std::filesystem::path& png, int channels) {
  const Pixels p = read_png(png, channels);
  Texture t;
  t.target_ = GL_TEXTURE_2D;
  glGenTextures(1, &t.id_);
  glBindTexture(GL_TEXTURE_2D, t.id_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // RGB and grey rows are not 4-byte aligned
  glTexImage2D(GL_TEXTURE_2D, 0, internal_format_of(channels), p.width, p.height, 0, format_of(channels),
               GL_UNSIGNED_BYTE, p.data.get());
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  return t;
}

Texture Texture::load_cube(const std::array<std::filesystem::path, 6>& faces) {
  Texture t;
  t.target_ = GL_TEXTURE_CUBE_MAP;
  glGenTextures(1, &t.id_);
  glBindTexture(GL_TEXTURE_CUBE_MAP, t.id_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (int face = 0; face < 6; ++face) {
    const Pixels p = read_png(faces[face], 3);  // throws: t's destructor frees the texture
    if (p.width != p.height) throw Error("cube-map face " + faces[face].string() + " is not square");
    // the file's top row is t = 0, as the face generator assumes (texture_patterns.h)
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, GL_RGB8, p.width, p.height, 0, GL_RGB,
                 GL_UNSIGNED_BYTE, p.data.get());
  }
  for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
    glTexParameteri(GL_TEXTURE_CUBE_MAP, wrap, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  return t;
}

}  // namespace clothsim
