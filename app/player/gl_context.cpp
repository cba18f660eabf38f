#include "gl_context.h"

#include <cstring>

namespace famc::player {
namespace {

// The last message of GLFW's error callback (GLFW reports errors only through it).
std::string& LastGlfwError() {
  static auto* message = new std::string();
  return *message;
}

void RecordGlfwError(int code, const char* description) {
  LastGlfwError() = "GLFW error " + std::to_string(code) + ": " + description;
}

}  // namespace

StatusOr<std::unique_ptr<GlfwSession>> GlfwSession::Start() {
  glfwSetErrorCallback(RecordGlfwError);
  if (glfwInit() != GLFW_TRUE)
    return InternalError("cannot initialise GLFW (is there an X display? run under xvfb-run): " +
                         LastGlfwError());
  return std::unique_ptr<GlfwSession>(new GlfwSession());
}

GlfwSession::~GlfwSession() { glfwTerminate(); }

StatusOr<WindowPtr> OpenGlWindow(int width, int height, bool visible, bool vsync,
                                 const std::string& title) {
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_DEPTH_BITS, 24);
  GLFWwindow* window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window) return InternalError("cannot create an OpenGL 3.3 core window: " + LastGlfwError());
  glfwMakeContextCurrent(window);
  glfwSwapInterval(vsync ? 1 : 0);
  return WindowPtr(window);
}

StatusOr<std::unique_ptr<OffscreenTarget>> OffscreenTarget::Create(int width, int height) {
  std::unique_ptr<OffscreenTarget> t(new OffscreenTarget());
  t->width_ = width;
  t->height_ = height;
  glGenFramebuffers(1, &t->framebuffer_);
  glBindFramebuffer(GL_FRAMEBUFFER, t->framebuffer_);
  glGenRenderbuffers(1, &t->colour_);
  glBindRenderbuffer(GL_RENDERBUFFER, t->colour_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t->colour_);
  glGenRenderbuffers(1, &t->depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, t->depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t->depth_);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    return InternalError("offscreen framebuffer " + std::to_string(width) + "x" +
                         std::to_string(height) + " is incomplete (status " +
                         std::to_string(status) + ")");
  return t;
}

OffscreenTarget::~OffscreenTarget() {
  glDeleteFramebuffers(1, &framebuffer_);
  glDeleteRenderbuffers(1, &colour_);
  glDeleteRenderbuffers(1, &depth_);
}

void OffscreenTarget::Bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glViewport(0, 0, width_, height_);
}

std::vector<uint8_t> OffscreenTarget::ReadRgb() const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  std::vector<uint8_t> rgb = ReadRgbPixels(width_, height_);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  return rgb;
}

std::vector<uint8_t> ReadRgbPixels(int width, int height) {
  const size_t row = static_cast<size_t>(width) * 3;
  std::vector<uint8_t> bottom_up(row * height);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, bottom_up.data());
  std::vector<uint8_t> top_down(bottom_up.size());
  for (int y = 0; y < height; ++y)
    std::memcpy(top_down.data() + y * row, bottom_up.data() + (height - 1 - y) * row, row);
  return top_down;
}

}  // namespace famc::player
