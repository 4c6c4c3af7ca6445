#pragma once
// The GLFW window with an OpenGL 3.3 core context.
#include <memory>
#include <string>

struct GLFWwindow;

namespace clothsim {

class Window {
 public:
  // Opens a window and makes its context current. Returns null and sets
  // `error` (one line, GLFW's own words) when there is no display or no GL 3.3.
  static std::unique_ptr<Window> open(int width, int height, const std::string& title, bool vsync,
                                      std::string& error);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  GLFWwindow* handle() const { return window_; }
  bool should_close() const;
  void request_close();
  void framebuffer_size(int& width, int& height) const;
  void window_size(int& width, int& height) const;  // in screen coordinates (the cursor's)
  // GLFW's content scale (1 on an ordinary screen, 2 on many HiDPI ones): how much larger text must be drawn.
  float content_scale() const;

 private:
  explicit Window(GLFWwindow* w) : window_(w) {}
  GLFWwindow* window_ = nullptr;
};

}  // namespace clothsim
