// GLFW initialisation, an OpenGL 3.3 core window, and an offscreen framebuffer.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "famc/status.h"
#include "gl_api.h"

namespace famc::player {

// glfwInit on construction, glfwTerminate on destruction. One at a time, main thread only.
class GlfwSession {
 public:
  static StatusOr<std::unique_ptr<GlfwSession>> Start();  // kUnavailable-like error: no display
  ~GlfwSession();

 private:
  GlfwSession() = default;
};

struct WindowDeleter {
  void operator()(GLFWwindow* w) const { glfwDestroyWindow(w); }
};
using WindowPtr = std::unique_ptr<GLFWwindow, WindowDeleter>;

// A window with a current GL 3.3 core (forward-compatible) context; `visible` false for offscreen
// work. Swap interval 0 (no vsync) when `vsync` is false.
StatusOr<WindowPtr> OpenGlWindow(int width, int height, bool visible, bool vsync,
                                 const std::string& title);

// An RGBA8 + depth framebuffer object of a fixed size (the hidden window's own framebuffer is
// not guaranteed to hold pixels). Needs the current context for its whole lifetime.
class OffscreenTarget {
 public:
  static StatusOr<std::unique_ptr<OffscreenTarget>> Create(int width, int height);
  ~OffscreenTarget();
  void Bind() const;  // also sets the viewport
  // RGB rows top to bottom (width * height * 3 bytes).
  std::vector<uint8_t> ReadRgb() const;
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  OffscreenTarget() = default;
  int width_ = 0, height_ = 0;
  GLuint framebuffer_ = 0, colour_ = 0, depth_ = 0;
};

// The bound read framebuffer's pixels as top-to-bottom RGB rows.
std::vector<uint8_t> ReadRgbPixels(int width, int height);

}  // namespace famc::player
