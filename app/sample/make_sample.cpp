// famc-make-sample: generates the bundled sample animation, or a refined version of it.
//
//   famc-make-sample OUT.pc2                                 the bundled sample
//   famc-make-sample --vertices N --frames F -o OUT.pc2      about N vertices, F frames
//
// Writes OUT.pc2 and OUT.obj (the connectivity) beside it, atomically. A procedurally animated
// articulated shape with two connected components: a tube of four bones bending at three joints
// with smooth (linear blend) skinning, and a ball that rides above the tip, bouncing and
// squashing. The bundled sample has 60 frames at 25 fps and 2204 vertices; --vertices refines both
// meshes by the same factor (the vertex count lands within about one tube ring of N) and --frames
// samples the same motion for longer at 25 fps, so a bigger input moves exactly like the small
// one. Deterministic: the same arguments always write the same bytes.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "cli_conventions.h"
#include "famc/animation.h"
#include "famc/io.h"

namespace {

constexpr int kBones = 4;
constexpr double kLength = 4.0;  // tube length, bones of length 1
constexpr double kRadius = 0.22;
constexpr double kBallRadius = 0.35;

// Sizes accepted on the command line: the generator holds the whole animation in memory.
constexpr int64_t kMinVertices = 100;
constexpr int64_t kMaxVertices = 10'000'000;
constexpr int64_t kMaxFrames = 100'000;
constexpr int64_t kMaxPositionFloats = int64_t{1} << 30;  // frames * vertices * 3 (4 GiB)

// Mesh resolution and length of the animation (the bundled sample's by default).
struct SampleSize {
  int frames = 60;
  int rings = 64;     // along the tube
  int segments = 28;  // around the tube
  int ball_stacks = 18;
  int ball_slices = 24;
  int64_t vertex_count() const {
    return int64_t{rings} * segments + 2 + int64_t{ball_stacks - 1} * ball_slices + 2;
  }
};

// The bundled sample refined by one factor in both directions of both meshes, then the ring
// count adjusted so that the vertex count is as close to `vertices` as whole rings allow.
SampleSize RefinedSize(int64_t vertices, int frames) {
  const SampleSize base;
  const double s = std::sqrt(static_cast<double>(vertices) / base.vertex_count());
  SampleSize size;
  size.frames = frames;
  size.segments = std::max(3, static_cast<int>(std::lround(base.segments * s)));
  size.ball_stacks = std::max(2, static_cast<int>(std::lround(base.ball_stacks * s)));
  size.ball_slices = std::max(3, static_cast<int>(std::lround(base.ball_slices * s)));
  const int64_t others = size.vertex_count() - int64_t{size.rings} * size.segments;
  size.rings = static_cast<int>(
      std::max<int64_t>(2, std::llround(static_cast<double>(vertices - others) / size.segments)));
  return size;
}

using Vec3 = std::array<double, 3>;

// Rigid transform: rotation R (row-major 3x3) and translation t.
struct Rigid {
  std::array<double, 9> r{1, 0, 0, 0, 1, 0, 0, 0, 1};
  Vec3 t{0, 0, 0};
  Vec3 Apply(const Vec3& p) const {
    return {r[0] * p[0] + r[1] * p[1] + r[2] * p[2] + t[0],
            r[3] * p[0] + r[4] * p[1] + r[5] * p[2] + t[1],
            r[6] * p[0] + r[7] * p[1] + r[8] * p[2] + t[2]};
  }
  Rigid Then(const Rigid& local) const {  // this * local
    Rigid out;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        out.r[i * 3 + j] =
            r[i * 3] * local.r[j] + r[i * 3 + 1] * local.r[3 + j] + r[i * 3 + 2] * local.r[6 + j];
    out.t = Apply(local.t);
    return out;
  }
};

// Rotation about z by a then about y by b, around pivot (x, 0, 0).
Rigid JointRotation(double pivot_x, double a, double b) {
  const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b);
  Rigid rz{{ca, -sa, 0, sa, ca, 0, 0, 0, 1}, {0, 0, 0}};
  Rigid ry{{cb, 0, sb, 0, 1, 0, -sb, 0, cb}, {0, 0, 0}};
  Rigid rot = ry.Then(rz);
  // p -> R (p - pivot) + pivot
  const Vec3 pivot{pivot_x, 0, 0};
  Vec3 rp = rot.Apply(pivot);
  rot.t = {pivot[0] - rp[0], pivot[1] - rp[1], pivot[2] - rp[2]};
  return rot;
}

// Bone world transforms at time t (seconds).
std::array<Rigid, kBones> Bones(double t) {
  const double w = 2 * std::numbers::pi / 2.4;  // one cycle per 2.4 s
  std::array<Rigid, kBones> bones;
  // The root sways and lifts slightly; every joint bends with its own phase.
  bones[0] = Rigid{};
  bones[0].t = {0.15 * std::sin(w * t), 0.1 * std::sin(2 * w * t), 0};
  for (int b = 1; b < kBones; ++b) {
    const double a = 0.55 * std::sin(w * t + 0.9 * b);
    const double yaw = 0.25 * std::sin(w * t * 0.5 + 1.3 * b);
    bones[b] = bones[b - 1].Then(JointRotation(static_cast<double>(b), a, yaw));
  }
  return bones;
}

// Blend weight of bone b at rest position x along the tube (smooth across each joint).
double BoneWeight(int b, double x) {
  auto smooth = [](double s) {  // 0 -> 1 over [-0.25, 0.25]
    s = std::clamp((s + 0.25) / 0.5, 0.0, 1.0);
    return s * s * (3 - 2 * s);
  };
  const double lower = b == 0 ? 1.0 : smooth(x - b);                       // enters at joint b
  const double upper = b == kBones - 1 ? 1.0 : 1.0 - smooth(x - (b + 1));  // leaves at joint b+1
  return lower * upper;
}

bool HasPc2Extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext == ".pc2";
}

famc::Animation MakeSample(const SampleSize& size) {
  const int kRings = size.rings, kSegments = size.segments;
  const int kBallStacks = size.ball_stacks, kBallSlices = size.ball_slices;
  const int kFrames = size.frames;
  std::vector<Vec3> rest;
  std::vector<famc::Triangle> tris;
  // Tube: rings of kSegments vertices, then one cap centre at each end.
  for (int i = 0; i < kRings; ++i) {
    const double x = kLength * i / (kRings - 1);
    const double taper = 1.0 - 0.35 * x / kLength;
    for (int j = 0; j < kSegments; ++j) {
      const double phi = 2 * std::numbers::pi * j / kSegments;
      rest.push_back({x, kRadius * taper * std::cos(phi), kRadius * taper * std::sin(phi)});
    }
  }
  auto ring = [kSegments](int i, int j) { return i * kSegments + (j % kSegments); };
  for (int i = 0; i + 1 < kRings; ++i)
    for (int j = 0; j < kSegments; ++j) {
      tris.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      tris.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
  const int cap0 = static_cast<int>(rest.size());
  rest.push_back({0, 0, 0});
  const int cap1 = static_cast<int>(rest.size());
  rest.push_back({kLength, 0, 0});
  for (int j = 0; j < kSegments; ++j) {
    tris.push_back({cap0, ring(0, j + 1), ring(0, j)});
    tris.push_back({cap1, ring(kRings - 1, j), ring(kRings - 1, j + 1)});
  }
  const int tube_vertices = static_cast<int>(rest.size());
  // Ball: a UV sphere (poles + stacks), centred at the origin in its own frame.
  const int ball_first = tube_vertices;
  rest.push_back({0, 0, kBallRadius});
  for (int s = 1; s < kBallStacks; ++s) {
    const double theta = std::numbers::pi * s / kBallStacks;
    for (int j = 0; j < kBallSlices; ++j) {
      const double phi = 2 * std::numbers::pi * j / kBallSlices;
      rest.push_back({kBallRadius * std::sin(theta) * std::cos(phi),
                      kBallRadius * std::sin(theta) * std::sin(phi),
                      kBallRadius * std::cos(theta)});
    }
  }
  const int south = static_cast<int>(rest.size());
  rest.push_back({0, 0, -kBallRadius});
  auto band = [&](int s, int j) {
    return ball_first + 1 + (s - 1) * kBallSlices + (j % kBallSlices);
  };
  for (int j = 0; j < kBallSlices; ++j) tris.push_back({ball_first, band(1, j), band(1, j + 1)});
  for (int s = 1; s + 1 < kBallStacks; ++s)
    for (int j = 0; j < kBallSlices; ++j) {
      tris.push_back({band(s, j), band(s + 1, j), band(s + 1, j + 1)});
      tris.push_back({band(s, j), band(s + 1, j + 1), band(s, j + 1)});
    }
  for (int j = 0; j < kBallSlices; ++j)
    tris.push_back({south, band(kBallStacks - 1, j + 1), band(kBallStacks - 1, j)});

  famc::Animation anim;
  anim.name = "sample";
  anim.vertex_count = static_cast<int32_t>(rest.size());
  anim.frame_count = kFrames;
  anim.frame_rate = 25.0;
  anim.triangles = tris;
  anim.positions.resize(static_cast<size_t>(kFrames) * rest.size() * 3);
  for (int f = 0; f < kFrames; ++f) {
    const double t = f / anim.frame_rate;
    const auto bones = Bones(t);
    for (int v = 0; v < tube_vertices; ++v) {
      Vec3 p{0, 0, 0};
      double wsum = 0;
      for (int b = 0; b < kBones; ++b) {
        const double w = BoneWeight(b, rest[v][0]);
        if (w <= 0) continue;
        const Vec3 q = bones[b].Apply(rest[v]);
        for (int a = 0; a < 3; ++a) p[a] += w * q[a];
        wsum += w;
      }
      float* out = anim.position(f, v);
      for (int a = 0; a < 3; ++a) out[a] = static_cast<float>(p[a] / wsum);
    }
    // The ball rides above the tip, bounces and squashes on landing (non-rigid, but smooth).
    const Vec3 tip = bones[kBones - 1].Apply({kLength, 0, 0});
    const double phase = std::fmod(t * 1.25, 1.0);
    const double hop = 4 * phase * (1 - phase);  // 0 at landing, 1 at the top
    const double squash = 1.0 - 0.25 * std::exp(-40 * phase * phase) -
                          0.25 * std::exp(-40 * (1 - phase) * (1 - phase));
    const double spin = 2 * std::numbers::pi * t * 0.4;
    for (int v = ball_first; v < anim.vertex_count; ++v) {
      const Vec3& r = rest[v];
      const double c = std::cos(spin), s = std::sin(spin);
      const Vec3 spun{c * r[0] - s * r[1], s * r[0] + c * r[1], r[2]};
      const double sx = 1.0 / std::sqrt(squash);
      float* out = anim.position(f, v);
      out[0] = static_cast<float>(tip[0] + spun[0] * sx);
      out[1] = static_cast<float>(tip[1] + spun[1] * sx);
      out[2] = static_cast<float>(tip[2] + kBallRadius + 0.45 + 0.6 * hop + spun[2] * squash);
    }
  }
  return anim;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"famc-make-sample: the bundled sample animation, or a refined version of it"};
  famc::app::UseFamcConventions(app, "famc-make-sample");
  std::string positional, output;
  int64_t vertices = 0, frames = 0;
  app.add_option("out", positional, "output .pc2 (OUT.obj is written beside it)");
  app.add_option("-o,--output", output, "output .pc2 (same as the positional argument)");
  app.add_option("--vertices", vertices,
                 "about this many vertices (" + std::to_string(kMinVertices) + ".." +
                     std::to_string(kMaxVertices) + "; default: the bundled sample's 2204)");
  app.add_option("--frames", frames,
                 "frames at 25 fps (1.." + std::to_string(kMaxFrames) + "; default 60)");
  FAMC_CLI_PARSE(app, argc, argv);
  auto fail = [](const std::string& message) {
    std::fprintf(stderr, "famc-make-sample: %s\n", message.c_str());
    return 1;
  };
  auto usage_error = [&app](const std::string& message) {
    std::fprintf(stderr, "famc-make-sample: %s\n%s\nRun with --help for more information.\n",
                 message.c_str(), famc::app::UsageLine(&app).c_str());
    return 2;
  };
  if (!positional.empty() && !output.empty() && positional != output)
    return usage_error("two outputs given: " + positional + " and " + output);
  if (output.empty()) output = positional;
  if (output.empty()) return usage_error("no output: give OUT.pc2 or -o OUT.pc2");
  if (!HasPc2Extension(output)) return usage_error("the output must be a .pc2 file, got " + output);
  SampleSize size;
  if (app.count("--frames")) {
    if (frames < 1 || frames > kMaxFrames)
      return usage_error("--frames must be in 1.." + std::to_string(kMaxFrames) + ", got " +
                         std::to_string(frames));
    size.frames = static_cast<int>(frames);
  }
  if (app.count("--vertices")) {
    if (vertices < kMinVertices || vertices > kMaxVertices)
      return usage_error("--vertices must be in " + std::to_string(kMinVertices) + ".." +
                         std::to_string(kMaxVertices) + ", got " + std::to_string(vertices));
    size = RefinedSize(vertices, size.frames);
  }
  const int64_t floats = size.vertex_count() * size.frames * 3;
  if (floats > kMaxPositionFloats)
    return usage_error(std::to_string(size.vertex_count()) + " vertices x " +
                       std::to_string(size.frames) + " frames = " + std::to_string(floats) +
                       " coordinates exceed the generator's limit of " +
                       std::to_string(kMaxPositionFloats) + " (4 GiB of floats)");
  const famc::Animation anim = MakeSample(size);
  if (famc::Status st = anim.Validate(); !st.ok()) return fail(st.ToString());
  if (famc::Status st = famc::WriteAnimation(anim, output); !st.ok()) return fail(st.ToString());
  std::printf("famc-make-sample: wrote %s (%d vertices, %zu triangles, %d frames)\n",
              output.c_str(), anim.vertex_count, anim.triangles.size(), anim.frame_count);
  return 0;
}
