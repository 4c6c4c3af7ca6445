#pragma once
// A depth texture rendered from the light (light_view.h), sampled with
// hardware depth comparison so the lit shader can filter its edges (PCF).
#include "gl.h"

namespace clothsim {

class ShadowMap {
 public:
#ifdef __EMSCRIPTEN__
  // texels per side; a quarter of the texels in the page, whose browser may
  // draw in software on the cores that step (docs/web.md, "Speed")
  static constexpr int size = 1024;
#else
  static constexpr int size = 2048;  // texels per side
#endif
  ShadowMap();
  ~ShadowMap();
  ShadowMap(const ShadowMap&) = delete;
  ShadowMap& operator=(const ShadowMap&) = delete;

  // Binds the map's framebuffer, clears it and sets the viewport; draw the casters, then end().
  void begin() const;
  // Back to the window's framebuffer.
  void end() const;
  void bind(int unit) const;

 private:
  GLuint framebuffer_ = 0, depth_ = 0;
};

}  // namespace clothsim
