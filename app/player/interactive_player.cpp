#include "interactive_player.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "gl_context.h"
#include "gpu_animation.h"
#include "png_io.h"

namespace famc::player {
namespace {

struct PlayerState {
  const DecodedParts* parts = nullptr;
  OrbitCamera camera;
  int32_t frame = 0;
  double frame_clock = 0;  // fractional frames accumulated while playing
  bool playing = true;
  bool loop = true;
  double speed = 1;
  ColourMode colour = ColourMode::kCluster;
  bool dragging = false;
  double last_x = 0, last_y = 0;
  bool screenshot_requested = false;
};

PlayerState& StateOf(GLFWwindow* window) {
  return *static_cast<PlayerState*>(glfwGetWindowUserPointer(window));
}

void Step(PlayerState& s, int32_t delta) {
  const int32_t n = s.parts->frame_count;
  int32_t f = s.frame + delta;
  if (s.loop)
    f = ((f % n) + n) % n;
  else
    f = std::clamp(f, 0, n - 1);
  s.frame = f;
}

void OnKey(GLFWwindow* window, int key, int, int action, int) {
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
  PlayerState& s = StateOf(window);
  switch (key) {
    case GLFW_KEY_SPACE:
      s.playing = !s.playing;
      break;
    case GLFW_KEY_RIGHT:
      s.playing = false;
      Step(s, 1);
      break;
    case GLFW_KEY_LEFT:
      s.playing = false;
      Step(s, -1);
      break;
    case GLFW_KEY_L:
      s.loop = !s.loop;
      break;
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD:
      s.speed = std::min(s.speed * 2, 64.0);
      break;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT:
      s.speed = std::max(s.speed / 2, 1.0 / 64);
      break;
    case GLFW_KEY_C:
      s.colour = static_cast<ColourMode>((static_cast<int>(s.colour) + 1) % kColourModeCount);
      break;
    case GLFW_KEY_S:
      s.screenshot_requested = true;
      break;
    case GLFW_KEY_ESCAPE:
    case GLFW_KEY_Q:
      glfwSetWindowShouldClose(window, GLFW_TRUE);
      break;
    default:
      break;
  }
}

void OnMouseButton(GLFWwindow* window, int button, int action, int) {
  if (button != GLFW_MOUSE_BUTTON_LEFT) return;
  PlayerState& s = StateOf(window);
  s.dragging = action == GLFW_PRESS;
  glfwGetCursorPos(window, &s.last_x, &s.last_y);
}

void OnCursor(GLFWwindow* window, double x, double y) {
  PlayerState& s = StateOf(window);
  if (s.dragging)
    s.camera.Orbit(static_cast<float>(x - s.last_x), static_cast<float>(y - s.last_y));
  s.last_x = x;
  s.last_y = y;
}

void OnScroll(GLFWwindow* window, double, double dy) {
  StateOf(window).camera.Zoom(static_cast<float>(dy));
}

void AdvancePlayback(PlayerState& s, double seconds) {
  if (!s.playing) return;
  const double rate = s.parts->frame_rate > 0 ? s.parts->frame_rate : 25.0;
  s.frame_clock += seconds * rate * s.speed;
  const double whole = std::floor(s.frame_clock);
  s.frame_clock -= whole;
  const int32_t n = s.parts->frame_count;
  if (!s.loop && s.frame + whole >= n - 1) {
    s.frame = n - 1;
    s.playing = false;
    return;
  }
  Step(s, static_cast<int32_t>(std::fmod(whole, n)));
}

void SaveScreenshot(int width, int height) {
  static int counter = 0;
  std::filesystem::path file;
  do {
    char name[32];
    std::snprintf(name, sizeof name, "famc-play-%04d.png", counter++);
    file = name;
  } while (std::filesystem::exists(file));
  glReadBuffer(GL_BACK);
  const Status s = WritePng(file, {width, height, ReadRgbPixels(width, height)});
  if (s.ok())
    std::printf("screenshot: %s\n", file.string().c_str());
  else
    std::fprintf(stderr, "famc-play: %s\n", s.ToString().c_str());
}

}  // namespace

Status RunInteractive(const LoadedStream& stream, const std::string& file_name) {
  FAMC_ASSIGN_OR_RETURN(auto session, GlfwSession::Start());
  FAMC_ASSIGN_OR_RETURN(WindowPtr window, OpenGlWindow(1280, 800, true, true, "famc-play"));
  FAMC_ASSIGN_OR_RETURN(auto gpu, GpuAnimation::Create(stream.parts));
  PlayerState state;
  state.parts = &stream.parts;
  state.camera.Frame(stream.parts.key_frame);
  glfwSetWindowUserPointer(window.get(), &state);
  glfwSetKeyCallback(window.get(), OnKey);
  glfwSetMouseButtonCallback(window.get(), OnMouseButton);
  glfwSetCursorPosCallback(window.get(), OnCursor);
  glfwSetScrollCallback(window.get(), OnScroll);

  double last_time = glfwGetTime(), title_time = last_time;
  int frames_drawn = 0;
  double fps = 0;
  while (!glfwWindowShouldClose(window.get())) {
    const double now = glfwGetTime();
    AdvancePlayback(state, now - last_time);
    last_time = now;
    int width = 0, height = 0;
    glfwGetFramebufferSize(window.get(), &width, &height);
    if (width > 0 && height > 0) {
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      glViewport(0, 0, width, height);
      glClearColor(0.12f, 0.12f, 0.14f, 1.0f);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      if (gpu->frame() != state.frame) gpu->SetFrame(state.frame);
      const float aspect = static_cast<float>(width) / height;
      gpu->Draw({state.camera.ViewProjection(aspect), state.camera.Eye(), state.colour});
      if (state.screenshot_requested) SaveScreenshot(width, height);
      state.screenshot_requested = false;
    }
    glfwSwapBuffers(window.get());
    ++frames_drawn;
    if (now - title_time >= 0.5) {
      fps = frames_drawn / (now - title_time);
      frames_drawn = 0;
      title_time = now;
    }
    char title[512];
    std::snprintf(title, sizeof title,
                  "famc-play %s | frame %d/%d | %.1f fps | decode %.0f ms | speed x%g | %s | %s%s",
                  file_name.c_str(), state.frame, stream.parts.frame_count - 1, fps,
                  stream.decode_seconds * 1000, state.speed, ColourModeName(state.colour),
                  state.playing ? "playing" : "paused", state.loop ? " | loop" : "");
    glfwSetWindowTitle(window.get(), title);
    glfwPollEvents();
  }
  gpu.reset();
  return Status::Ok();
}

}  // namespace famc::player
