#include "gpu_animation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "famc_shaders.h"
#include "gl_program.h"

namespace famc::player {
namespace {

constexpr int kAttributePairs = 4;

struct PackedWeights {
  std::vector<std::array<int32_t, 4>> clusters;
  std::vector<std::array<float, 4>> weights;
  std::vector<std::array<int32_t, 2>> extra_index;  // offset, count into `extra`
  std::vector<std::array<float, 2>> extra;          // cluster id (exact in float), weight
};

PackedWeights PackWeights(const VertexWeights& w, int32_t vertex_count) {
  PackedWeights p;
  p.clusters.assign(vertex_count, {0, 0, 0, 0});
  p.weights.assign(vertex_count, {0, 0, 0, 0});
  p.extra_index.assign(vertex_count, {0, 0});
  for (int32_t v = 0; v < vertex_count; ++v) {
    const int32_t begin = w.offset[v], end = w.offset[v + 1];
    for (int32_t i = begin; i < end && i - begin < kAttributePairs; ++i) {
      p.clusters[v][i - begin] = w.cluster[i];
      p.weights[v][i - begin] = w.weight[i];
    }
    if (end - begin > kAttributePairs) {
      p.extra_index[v] = {static_cast<int32_t>(p.extra.size()), end - begin - kAttributePairs};
      for (int32_t i = begin + kAttributePairs; i < end; ++i)
        p.extra.push_back({static_cast<float>(w.cluster[i]), w.weight[i]});
    }
  }
  if (p.extra.empty()) p.extra.push_back({0, 0});  // a texture buffer needs storage
  return p;
}

template <typename T>
GLuint MakeBuffer(GLenum target, const std::vector<T>& data, GLenum usage) {
  GLuint buffer = 0;
  glGenBuffers(1, &buffer);
  glBindBuffer(target, buffer);
  glBufferData(target, static_cast<GLsizeiptr>(data.size() * sizeof(T)), data.data(), usage);
  return buffer;
}

GLuint MakeBufferTexture(GLuint buffer, GLenum format) {
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_BUFFER, texture);
  glTexBuffer(GL_TEXTURE_BUFFER, format, buffer);
  return texture;
}

}  // namespace

const char* ColourModeName(ColourMode mode) {
  switch (mode) {
    case ColourMode::kGrey:
      return "grey";
    case ColourMode::kCluster:
      return "cluster";
    case ColourMode::kOwnWeight:
      return "w0";
    case ColourMode::kResidual:
      return "residual";
  }
  return "?";
}

StatusOr<std::unique_ptr<GpuAnimation>> GpuAnimation::Create(const DecodedParts& parts) {
  std::unique_ptr<GpuAnimation> gpu(new GpuAnimation(parts));
  FAMC_RETURN_IF_ERROR(gpu->Upload());
  if (parts.frame_count > 0) gpu->SetFrame(0);
  return gpu;
}

Status GpuAnimation::Upload() {
  const int32_t n = parts_.vertex_count;
  const PackedWeights packed = PackWeights(parts_.weights, n);
  GLint max_texels = 0;
  glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &max_texels);
  if (int64_t{3} * parts_.cluster_count > max_texels ||
      static_cast<int64_t>(packed.extra.size()) > max_texels)
    return ResourceExhaustedError("the stream needs " + std::to_string(3 * parts_.cluster_count) +
                                  " transform texels and " + std::to_string(packed.extra.size()) +
                                  " extra weight texels; GL_MAX_TEXTURE_BUFFER_SIZE is " +
                                  std::to_string(max_texels));
  const std::string fragment =
      SpliceAfterVersion(famc::shaders::kPlayerShadeFrag, famc::shaders::kColormaps);
  FAMC_ASSIGN_OR_RETURN(program_,
                        LinkProgram(famc::shaders::kPlayerSkinningVert, fragment, {"v_position"}));
  glUseProgram(program_);
  glUniform1i(glGetUniformLocation(program_, "u_transforms"), 0);
  glUniform1i(glGetUniformLocation(program_, "u_extra_weights"), 1);
  u_view_projection_ = glGetUniformLocation(program_, "u_view_projection");
  u_colour_mode_ = glGetUniformLocation(program_, "u_colour_mode");
  u_scalar_max_ = glGetUniformLocation(program_, "u_scalar_max");
  u_eye_position_ = glGetUniformLocation(program_, "u_eye_position");

  glGenVertexArrays(1, &vao_);
  glBindVertexArray(vao_);
  key_buffer_ = MakeBuffer(GL_ARRAY_BUFFER, parts_.key_frame, GL_STATIC_DRAW);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(0);
  residual_buffer_ =
      MakeBuffer(GL_ARRAY_BUFFER, std::vector<float>(static_cast<size_t>(n) * 3), GL_STREAM_DRAW);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(1);
  cluster_buffer_ = MakeBuffer(GL_ARRAY_BUFFER, packed.clusters, GL_STATIC_DRAW);
  glVertexAttribIPointer(2, 4, GL_INT, 0, nullptr);
  glEnableVertexAttribArray(2);
  weight_buffer_ = MakeBuffer(GL_ARRAY_BUFFER, packed.weights, GL_STATIC_DRAW);
  glVertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(3);
  extra_index_buffer_ = MakeBuffer(GL_ARRAY_BUFFER, packed.extra_index, GL_STATIC_DRAW);
  glVertexAttribIPointer(4, 2, GL_INT, 0, nullptr);
  glEnableVertexAttribArray(4);
  element_buffer_ = MakeBuffer(GL_ELEMENT_ARRAY_BUFFER, parts_.triangles, GL_STATIC_DRAW);
  glBindVertexArray(0);

  transform_buffer_ = MakeBuffer(
      GL_TEXTURE_BUFFER,
      std::vector<float>(static_cast<size_t>(std::max(parts_.cluster_count, 1)) * kTransformFloats),
      GL_STREAM_DRAW);
  transform_texture_ = MakeBufferTexture(transform_buffer_, GL_RGBA32F);
  extra_weight_buffer_ = MakeBuffer(GL_TEXTURE_BUFFER, packed.extra, GL_STATIC_DRAW);
  extra_weight_texture_ = MakeBufferTexture(extra_weight_buffer_, GL_RG32F);
  feedback_buffer_ = MakeBuffer(GL_TRANSFORM_FEEDBACK_BUFFER,
                                std::vector<float>(static_cast<size_t>(n) * 3), GL_STREAM_READ);

  for (size_t i = 0; i + 2 < parts_.residuals.size(); i += 3) {
    const float* e = parts_.residuals.data() + i;
    max_residual_ = std::max(max_residual_, std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]));
  }
  if (const GLenum error = glGetError(); error != GL_NO_ERROR)
    return InternalError("OpenGL error " + std::to_string(error) + " while uploading the stream");
  return Status::Ok();
}

GpuAnimation::~GpuAnimation() {
  const GLuint buffers[] = {key_buffer_,      residual_buffer_,    cluster_buffer_,
                            weight_buffer_,   extra_index_buffer_, element_buffer_,
                            feedback_buffer_, transform_buffer_,   extra_weight_buffer_};
  glDeleteBuffers(static_cast<GLsizei>(std::size(buffers)), buffers);
  const GLuint textures[] = {transform_texture_, extra_weight_texture_};
  glDeleteTextures(2, textures);
  glDeleteVertexArrays(1, &vao_);
  glDeleteProgram(program_);
}

void GpuAnimation::SetFrame(int32_t frame) {
  frame_ = frame;
  const std::span<const float> transforms = parts_.frame_transforms(frame);
  glBindBuffer(GL_TEXTURE_BUFFER, transform_buffer_);
  glBufferSubData(GL_TEXTURE_BUFFER, 0, static_cast<GLsizeiptr>(transforms.size_bytes()),
                  transforms.data());
  const std::span<const float> residuals = parts_.frame_residuals(frame);
  glBindBuffer(GL_ARRAY_BUFFER, residual_buffer_);
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(residuals.size_bytes()),
                  residuals.data());
}

void GpuAnimation::Draw(const DrawParams& params) const {
  glUseProgram(program_);
  glUniformMatrix4fv(u_view_projection_, 1, GL_FALSE, params.view_projection.data());
  glUniform1i(u_colour_mode_, static_cast<int>(params.colour));
  glUniform1f(u_scalar_max_, max_residual_);
  glUniform3fv(u_eye_position_, 1, params.eye.data());
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_BUFFER, transform_texture_);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_BUFFER, extra_weight_texture_);
  glEnable(GL_DEPTH_TEST);
  glBindVertexArray(vao_);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(parts_.triangles.size() * 3), GL_UNSIGNED_INT,
                 nullptr);
  glBindVertexArray(0);
}

std::vector<float> GpuAnimation::ReadBackPositions() const {
  RunFeedback();
  std::vector<float> out(static_cast<size_t>(parts_.vertex_count) * 3);
  glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, feedback_buffer_);
  glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0,
                     static_cast<GLsizeiptr>(out.size() * sizeof(float)), out.data());
  return out;
}

void GpuAnimation::RunFeedback() const {
  glUseProgram(program_);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_BUFFER, transform_texture_);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_BUFFER, extra_weight_texture_);
  glEnable(GL_RASTERIZER_DISCARD);
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, feedback_buffer_);
  glBindVertexArray(vao_);
  glBeginTransformFeedback(GL_POINTS);
  glDrawArrays(GL_POINTS, 0, parts_.vertex_count);
  glEndTransformFeedback();
  glBindVertexArray(0);
  glDisable(GL_RASTERIZER_DISCARD);
}

}  // namespace famc::player
