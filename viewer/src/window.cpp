#include "window.h"

#include <GLFW/glfw3.h>

#include <cmath>

namespace clothsim {
namespace {

// GLFW reports errors through a callback; keep the last one for our one-line message.
std::string last_glfw_error;
void record_error(int, const char* description) { last_glfw_error = description ? description : "unknown"; }

}  // namespace

std::unique_ptr<Window> Window::open(int width, int height, const std::string& title, bool vsync,
                                     std::string& error) {
  glfwSetErrorCallback(record_error);
  last_glfw_error.clear();
  if (!glfwInit()) {
    error = "no display to open a window on (" + last_glfw_error + ")";
    return nullptr;
  }
#ifdef __EMSCRIPTEN__
  // the page's context draws without multisampling: a browser without a GPU
  // rasterises on the cores that step, and 4 samples cost it about a third of
  // its drawing (docs/web.md, "Speed")
  glfwWindowHint(GLFW_SAMPLES, 0);
#else
  glfwWindowHint(GLFW_SAMPLES, 4);
#endif
#ifndef __EMSCRIPTEN__  // in the page: a WebGL 2 context on the canvas, sized by the page
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);  // 1024 x 800 stays as large on a HiDPI screen
#endif
  GLFWwindow* w = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!w) {
    error = "cannot open an OpenGL 3.3 window (" + last_glfw_error + ")";
    glfwTerminate();
    return nullptr;
  }
  glfwMakeContextCurrent(w);
  glfwSwapInterval(vsync ? 1 : 0);
  return std::unique_ptr<Window>(new Window(w));
}

Window::~Window() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

bool Window::should_close() const { return glfwWindowShouldClose(window_); }
void Window::request_close() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
void Window::framebuffer_size(int& width, int& height) const { glfwGetFramebufferSize(window_, &width, &height); }
void Window::window_size(int& width, int& height) const { glfwGetWindowSize(window_, &width, &height); }

float Window::content_scale() const {
  [[maybe_unused]] float x = 1, y = 1;
#ifndef __EMSCRIPTEN__  // emscripten's GLFW has no content scale: the page draws at CSS pixels
  glfwGetWindowContentScale(window_, &x, &y);
#endif
  return x > 0 && std::isfinite(x) ? x : 1.0f;
}

}  // namespace clothsim
