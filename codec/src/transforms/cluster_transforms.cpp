#include "transforms/cluster_transforms.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "bitstream/stream_format.h"
#include "core/thread_pool.h"
#include "entropy/binarization.h"

namespace famc {

ClusterGeometry BuildClusterGeometry(std::span<const float> key, std::span<const int32_t> partition,
                                     int32_t cluster_count, ControlPointBasis basis) {
  ClusterGeometry g;
  const int32_t n_vertices = static_cast<int32_t>(partition.size());
  g.cluster_count = cluster_count;
  g.member_offset.assign(cluster_count + 1, 0);
  for (int32_t c : partition) ++g.member_offset[c + 1];
  for (int32_t c = 0; c < cluster_count; ++c) g.member_offset[c + 1] += g.member_offset[c];
  g.members.resize(n_vertices);
  std::vector<int32_t> fill(g.member_offset.begin(), g.member_offset.end() - 1);
  for (int32_t v = 0; v < n_vertices; ++v) g.members[fill[partition[v]]++] = v;

  // Global scale for the regulariser: mean squared extent of the key frame.
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (int32_t v = 0; v < n_vertices; ++v)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], double(key[v * 3 + a]));
      hi[a] = std::max(hi[a], double(key[v * 3 + a]));
    }
  double diag2 = 0;
  for (int a = 0; a < 3 && n_vertices > 0; ++a) diag2 += (hi[a] - lo[a]) * (hi[a] - lo[a]);
  if (!(diag2 > 0)) diag2 = 1;

  g.centroid.resize(cluster_count);
  g.radius.resize(cluster_count);
  g.inverse_scatter.resize(cluster_count);
  g.regulariser.resize(cluster_count);
  g.basis_origin.resize(cluster_count);
  g.basis_scale.resize(cluster_count);
  for (int32_t c = 0; c < cluster_count; ++c) {
    const int32_t b = g.member_offset[c], e = g.member_offset[c + 1];
    const double n = std::max(1, e - b);
    double m[3] = {0, 0, 0};
    for (int32_t i = b; i < e; ++i)
      for (int a = 0; a < 3; ++a) m[a] += key[g.members[i] * 3 + a];
    for (double& x : m) x /= n;
    Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
    for (int32_t i = b; i < e; ++i) {
      Eigen::Vector3d d(key[g.members[i] * 3] - m[0], key[g.members[i] * 3 + 1] - m[1],
                        key[g.members[i] * 3 + 2] - m[2]);
      s += d * d.transpose();
    }
    // μ is tiny against a well-spread cluster's scatter; it only decides the directions in which
    // the cluster has no extent (fewer than 4 vertices, or coplanar), where L falls back to I.
    const double mu = 1e-6 * s.trace() + 1e-10 * diag2 * n;
    const Eigen::Matrix3d inv = (s + mu * Eigen::Matrix3d::Identity()).inverse();
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) g.inverse_scatter[c][r * 3 + k] = inv(r, k);
    g.regulariser[c] = mu;
    g.centroid[c] = {m[0], m[1], m[2]};
    g.radius[c] = std::max(std::sqrt(s.trace() / n), 1e-6 * std::sqrt(diag2));
    if (basis == ControlPointBasis::kCentroidRadius) {
      g.basis_origin[c] = g.centroid[c];
      g.basis_scale[c] = g.radius[c];
    } else {
      g.basis_origin[c] = {0, 0, 0};
      g.basis_scale[c] = 1.0;
    }
  }
  return g;
}

std::vector<Affine> FitClusterTransforms(const Animation& anim, std::span<const float> key,
                                         const ClusterGeometry& g, int32_t first, int32_t last,
                                         int threads) {
  const int32_t k_count = g.cluster_count;
  std::vector<Affine> out(static_cast<size_t>(last - first) * k_count);
  ParallelFor(last - first, threads, [&](int64_t begin, int64_t end) {
    for (int64_t fi = begin; fi < end; ++fi) {
      const float* frame = anim.position(static_cast<int32_t>(first + fi), 0);
      for (int32_t c = 0; c < k_count; ++c) {
        const int32_t b = g.member_offset[c], e = g.member_offset[c + 1];
        const auto& m = g.centroid[c];
        double pbar[3] = {0, 0, 0};
        for (int32_t i = b; i < e; ++i)
          for (int a = 0; a < 3; ++a) pbar[a] += frame[g.members[i] * 3 + a];
        const double n = std::max(1, e - b);
        for (double& x : pbar) x /= n;
        // D = Σ (p - p̄)(x - m)ᵀ + μ I ; L = D (S + μ I)^-1 ; t = p̄ - L m.
        double d[9] = {0};
        for (int32_t i = b; i < e; ++i) {
          const int32_t v = g.members[i];
          double xp[3], pp[3];
          for (int a = 0; a < 3; ++a) {
            xp[a] = key[v * 3 + a] - m[a];
            pp[a] = frame[v * 3 + a] - pbar[a];
          }
          for (int r = 0; r < 3; ++r)
            for (int k = 0; k < 3; ++k) d[r * 3 + k] += pp[r] * xp[k];
        }
        for (int r = 0; r < 3; ++r) d[r * 4] += g.regulariser[c];
        Affine& a = out[fi * k_count + c];
        const auto& inv = g.inverse_scatter[c];
        for (int r = 0; r < 3; ++r)
          for (int k = 0; k < 3; ++k)
            a.l[r * 3 + k] =
                d[r * 3] * inv[k] + d[r * 3 + 1] * inv[3 + k] + d[r * 3 + 2] * inv[6 + k];
        for (int r = 0; r < 3; ++r)
          a.t[r] = pbar[r] - (a.l[r * 3] * m[0] + a.l[r * 3 + 1] * m[1] + a.l[r * 3 + 2] * m[2]);
      }
    }
  });
  return out;
}

ControlPoints ControlPointsOf(const Affine& a, const ClusterGeometry& g, int32_t c) {
  ControlPoints p;
  const auto& o = g.basis_origin[c];
  const double s = g.basis_scale[c];
  double y[3];
  a.Apply(o.data(), y);
  for (int r = 0; r < 3; ++r) p[r] = y[r];
  for (int k = 0; k < 3; ++k)
    for (int r = 0; r < 3; ++r) p[3 * (k + 1) + r] = y[r] + s * a.l[r * 3 + k];
  return p;
}

Affine AffineFromControlPoints(const ControlPoints& p, const ClusterGeometry& g, int32_t c) {
  Affine a;
  const auto& o = g.basis_origin[c];
  const double s = g.basis_scale[c];
  for (int k = 0; k < 3; ++k)
    for (int r = 0; r < 3; ++r) a.l[r * 3 + k] = (p[3 * (k + 1) + r] - p[r]) / s;
  for (int r = 0; r < 3; ++r)
    a.t[r] = p[r] - (a.l[r * 3] * o[0] + a.l[r * 3 + 1] * o[1] + a.l[r * 3 + 2] * o[2]);
  return a;
}

// Improvement 3.5: paper eq. 3 with our basis scale.
void CrossProductPrediction(const double* p, double basis_scale, CrossProductScale mode,
                            double out[3]) {
  const double u[3] = {p[3] - p[0], p[4] - p[1], p[5] - p[2]};
  const double v[3] = {p[6] - p[0], p[7] - p[1], p[8] - p[2]};
  double s = basis_scale;
  if (mode == CrossProductScale::kGeometricMean) {
    const double nu = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    const double nv = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    s = std::sqrt(nu * nv);
  }
  if (!(s > 1e-300)) s = basis_scale;
  out[0] = p[0] + (u[1] * v[2] - u[2] * v[1]) / s;
  out[1] = p[1] + (u[2] * v[0] - u[0] * v[2]) / s;
  out[2] = p[2] + (u[0] * v[1] - u[1] * v[0]) / s;
}

namespace {

// Prediction of control point coordinate block `point` (0..3) of the current frame from the
// previous decoded frame and the already decoded points of the current frame.
void Predict(int point, const ControlPoints& prev, const ControlPoints& cur, double scale,
             const TransformCodingParams& params, double pred[3]) {
  if (point == 0) {
    for (int r = 0; r < 3; ++r) pred[r] = prev[r];
    return;
  }
  if (point == 3 && params.cross_product) {
    // Cross-product prediction plus the previous frame's deviation from it (non-rigid parts of
    // the motion are smooth in time).
    double xc[3], xp[3];
    CrossProductPrediction(cur.data(), scale, params.cross_scale, xc);
    CrossProductPrediction(prev.data(), scale, params.cross_scale, xp);
    for (int r = 0; r < 3; ++r) pred[r] = xc[r] + (prev[9 + r] - xp[r]);
    return;
  }
  for (int r = 0; r < 3; ++r) pred[r] = cur[r] + (prev[3 * point + r] - prev[r]);
}

// Codes the control points of `frames` frames x K clusters; `stop()` is asked after each frame
// (the decoder stops at the first frame read past its chunk's end: the result is then shorter).
template <typename CodeValue, typename Stop>
std::vector<Affine> CodeSegment(const ClusterGeometry& g, int32_t frames,
                                const TransformCodingParams& params, CodeValue&& code,
                                Stop&& stop) {
  const int32_t k_count = g.cluster_count;
  // Grown frame by frame: a decoder that stops early has allocated for what it decoded only.
  std::vector<Affine> decoded;
  std::vector<ControlPoints> prev(k_count);
  for (int32_t c = 0; c < k_count; ++c) prev[c] = ControlPointsOf(Affine{}, g, c);
  for (int32_t f = 0; f < frames; ++f) {
    decoded.resize(static_cast<size_t>(f + 1) * k_count);
    for (int32_t c = 0; c < k_count; ++c) {
      ControlPoints cur{};
      for (int point = 0; point < 4; ++point) {
        double pred[3];
        Predict(point, prev[c], cur, g.basis_scale[c], params, pred);
        for (int r = 0; r < 3; ++r) {
          const int64_t q = code(f, c, point, r, pred[r]);
          cur[3 * point + r] = pred[r] + static_cast<double>(q) * params.step;
        }
      }
      decoded[static_cast<size_t>(f) * k_count + c] = AffineFromControlPoints(cur, g, c);
      prev[c] = cur;
    }
    if (stop()) break;
  }
  return decoded;
}

}  // namespace

std::vector<Affine> EncodeTransformSegment(BinEncoder& encoder, std::span<const Affine> fitted,
                                           const ClusterGeometry& g, int32_t frames,
                                           const TransformCodingParams& params) {
  std::vector<SignedCoder> coders(4, SignedCoder(14, 0));
  const int32_t k_count = g.cluster_count;
  int32_t cached_f = -1, cached_c = -1;
  ControlPoints target{};
  return CodeSegment(
      g, frames, params,
      [&](int32_t f, int32_t c, int point, int r, double pred) {
        if (f != cached_f || c != cached_c) {
          target = ControlPointsOf(fitted[static_cast<size_t>(f) * k_count + c], g, c);
          cached_f = f;
          cached_c = c;
        }
        const int64_t q = std::llround((target[3 * point + r] - pred) / params.step);
        coders[point].Encode(encoder, q);
        return q;
      },
      [] { return false; });
}

std::vector<Affine> DecodeTransformSegment(BinDecoder& decoder, const ClusterGeometry& g,
                                           int32_t frames, const TransformCodingParams& params) {
  std::vector<SignedCoder> coders(4, SignedCoder(14, 0));
  return CodeSegment(
      g, frames, params,
      [&](int32_t, int32_t, int point, int, double) { return coders[point].Decode(decoder); },
      [&] { return decoder.failed(); });
}

Status CheckTransformSegmentSize(int32_t segment, int32_t frames, int32_t cluster_count,
                                 uint64_t chunk_bytes, int64_t max_transforms_per_byte) {
  const int64_t transforms = int64_t{frames} * cluster_count;
  if (transforms <= PerByteAllowance(chunk_bytes, max_transforms_per_byte)) return Status::Ok();
  return ResourceExhaustedError(
      "chunk TRNS of segment " + std::to_string(segment) + ": " + std::to_string(frames) +
      " frames x " + std::to_string(cluster_count) + " clusters = " + std::to_string(transforms) +
      " transforms from " + std::to_string(chunk_bytes) +
      " bytes exceed Limits::max_transforms_per_byte (" + std::to_string(max_transforms_per_byte) +
      " per byte)");
}

}  // namespace famc
