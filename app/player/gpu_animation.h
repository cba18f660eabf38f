// A decoded stream on the GPU: key frame and skinning weights as static vertex attributes,
// the current frame's cluster transforms in a texture buffer and its residuals in a vertex
// buffer, both updated with glBufferSubData; the vertex shader (shaders/player_skinning_vert.glsl)
// reconstructs p = Σ_k w_k A_k x + e.
//
// Weight layout: the first four (cluster, weight) pairs of a vertex are two vertex attributes
// (ivec4 + vec4, padded with weight 0); further pairs go to an RG32F texture buffer addressed by
// a per-vertex (offset, count) attribute.
//
// Needs a current OpenGL 3.3 core context for every call, the same one for the whole lifetime
// (the destructor deletes the GL objects). Not thread-safe. Keeps a reference to `parts`, which
// must outlive it.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "famc/status.h"
#include "famc/stream_parts.h"
#include "gl_api.h"
#include "orbit_camera.h"

namespace famc::player {

enum class ColourMode { kGrey = 0, kCluster = 1, kOwnWeight = 2, kResidual = 3 };
inline constexpr int kColourModeCount = 4;
const char* ColourModeName(ColourMode mode);

struct DrawParams {
  Mat4 view_projection{};
  Vec3 eye{0, 0, 1};
  ColourMode colour = ColourMode::kGrey;
};

class GpuAnimation {
 public:
  // kResourceExhausted when the transforms or extra weights exceed GL_MAX_TEXTURE_BUFFER_SIZE;
  // kInternal when a shader does not compile.
  static StatusOr<std::unique_ptr<GpuAnimation>> Create(const DecodedParts& parts);
  ~GpuAnimation();
  GpuAnimation(const GpuAnimation&) = delete;
  GpuAnimation& operator=(const GpuAnimation&) = delete;

  // Uploads frame `frame`'s transforms and residuals. Precondition: 0 <= frame < frame_count.
  void SetFrame(int32_t frame);
  int32_t frame() const { return frame_; }
  // Draws the triangles into the bound framebuffer (depth test on).
  void Draw(const DrawParams& params) const;
  // Reconstructs the current frame by transform feedback (rasteriser off) and reads it back:
  // vertex_count * 3 floats.
  std::vector<float> ReadBackPositions() const;
  // The transform feedback pass of ReadBackPositions without the read-back (for benchmarks).
  void RunFeedback() const;
  // Largest residual length over all frames (the range of ColourMode::kResidual).
  float max_residual() const { return max_residual_; }

 private:
  explicit GpuAnimation(const DecodedParts& parts) : parts_(parts) {}
  Status Upload();

  const DecodedParts& parts_;
  int32_t frame_ = -1;
  float max_residual_ = 0;
  GLuint program_ = 0, vao_ = 0;
  GLuint key_buffer_ = 0, residual_buffer_ = 0, cluster_buffer_ = 0, weight_buffer_ = 0;
  GLuint extra_index_buffer_ = 0, element_buffer_ = 0, feedback_buffer_ = 0;
  GLuint transform_buffer_ = 0, transform_texture_ = 0;
  GLuint extra_weight_buffer_ = 0, extra_weight_texture_ = 0;
  GLint u_view_projection_ = -1, u_colour_mode_ = -1, u_scalar_max_ = -1, u_eye_position_ = -1;
};

}  // namespace famc::player
