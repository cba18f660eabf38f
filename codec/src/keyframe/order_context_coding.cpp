#include "keyframe/order_context_coding.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>

#include "bitstream/byte_io.h"
#include "entropy/binarization.h"
#include "entropy/cabac.h"
#include "keyframe/mesh_leftovers.h"
#include "keyframe/order_side_info.h"

namespace famc {
namespace {

constexpr size_t kVertexCandidates = 8;
constexpr int kRecentTriangles = 8;
constexpr size_t kTriangleCandidates = 16;
constexpr size_t kCornerCandidates = 16;

// The encoder and the decoder walk the same code; Io says which direction the bins go. In the
// encoder, a value argument is the value to send and the return value echoes it; in the
// decoder the argument is ignored and the decoded value is returned.
struct EncoderIo {
  static constexpr bool kEncoding = true;
  BinEncoder coder;
  int Bit(int bit, BinModel& model) {
    coder.Encode(bit, model);
    return bit;
  }
  int64_t Signed(int64_t value, SignedCoder& c) {
    c.Encode(coder, value);
    return value;
  }
  uint64_t Unsigned(uint64_t value, UnsignedCoder& c) {
    c.Encode(coder, value);
    return value;
  }
  uint64_t Bypass(uint64_t value, int count) {
    coder.EncodeBypassBits(value, count);
    return value;
  }
  bool failed() const { return false; }
};

struct DecoderIo {
  static constexpr bool kEncoding = false;
  BinDecoder coder;
  int Bit(int, BinModel& model) { return coder.Decode(model); }
  int64_t Signed(int64_t, SignedCoder& c) { return c.Decode(coder); }
  uint64_t Unsigned(uint64_t, UnsignedCoder& c) { return c.Decode(coder); }
  uint64_t Bypass(uint64_t, int count) { return coder.DecodeBypassBits(count); }
  bool failed() const { return coder.failed(); }
};

// A signed rank offset (|value| < 2^kMaxClass) by magnitude class: c = bit width of |value|
// as a context-coded unary number, the sign (context), the bit below the leading one (context
// per class) and the rest in bypass. Large offsets (a jump across the mesh) cost about their
// bit width plus the class's entropy, where Exp-Golomb would spend twice the width.
struct ClassCoder {
  static constexpr int kMaxClass = 40;
  std::array<BinModel, kMaxClass> unary;
  BinModel sign;
  std::array<BinModel, kMaxClass + 1> second;
};

template <class Io>
int64_t CodeClassed(Io& io, ClassCoder& c, int64_t value) {
  const uint64_t magnitude = value < 0 ? uint64_t(-value) : uint64_t(value);
  const int wanted = std::bit_width(magnitude);
  int width = 0;
  while (width < ClassCoder::kMaxClass && io.Bit(wanted > width ? 1 : 0, c.unary[width])) ++width;
  if (width == 0) return 0;
  const int negative = io.Bit(value < 0 ? 1 : 0, c.sign);
  uint64_t m = 1;
  if (width >= 2) m = (m << 1) | io.Bit(int((magnitude >> (width - 2)) & 1), c.second[width]);
  if (width >= 3)
    m = (m << (width - 2)) | io.Bypass(magnitude & ((uint64_t{1} << (width - 2)) - 1), width - 2);
  return negative ? -int64_t(m) : int64_t(m);
}

// A value in [0, count) as a truncated unary code, bin i with models[min(i, size - 1)].
template <class Io, size_t N>
size_t CodeIndex(Io& io, std::array<BinModel, N>& models, size_t count, size_t value) {
  size_t i = 0;
  while (i + 1 < count && io.Bit(value > i ? 1 : 0, models[std::min(i, N - 1)])) ++i;
  return i;
}

// A subset of {0..n-1} (all of it, or none when `full` is false) with ranks: a Fenwick tree of
// presence bits. Add and Remove take a non-member and a member respectively.
class RankSet {
 public:
  explicit RankSet(int64_t n, bool full = true) : tree_(n + 1, 0), size_(full ? n : 0) {
    for (int64_t i = 1; full && i <= n; ++i) tree_[i] = i & -i;
    while ((int64_t{1} << (log_ + 1)) <= n) ++log_;
  }
  void Add(int64_t i) { Change(i, 1); }
  void Remove(int64_t i) { Change(i, -1); }
  // Members < i.
  int64_t Rank(int64_t i) const {
    int64_t r = 0;
    for (; i > 0; i -= i & -i) r += tree_[i];
    return r;
  }
  // The member of rank k (precondition 0 <= k < size()).
  int64_t Select(int64_t k) const {
    int64_t pos = 0;
    for (int b = log_; b >= 0; --b) {
      const int64_t next = pos + (int64_t{1} << b);
      if (next < static_cast<int64_t>(tree_.size()) && tree_[next] <= k) {
        pos = next;
        k -= tree_[next];
      }
    }
    return pos;
  }
  int64_t size() const { return size_; }

 private:
  void Change(int64_t i, int delta) {
    size_ += delta;
    for (++i; i < static_cast<int64_t>(tree_.size()); i += i & -i) tree_[i] += delta;
  }

  std::vector<int64_t> tree_;
  int64_t size_;
  int log_ = 0;
};

// A member of `set` sent as a signed rank relative to `base`; -1 for an impossible rank.
template <class Io>
int64_t CodeRanked(Io& io, ClassCoder& coder, const RankSet& set, int64_t base, int64_t value) {
  const int64_t base_rank = set.Rank(base);
  const int64_t rank =
      base_rank + CodeClassed(io, coder, Io::kEncoding ? set.Rank(value) - base_rank : 0);
  if (rank < 0 || rank >= set.size()) return -1;
  return set.Select(rank);
}

// Neighbours of each point (CSR, sorted, no repeats).
struct PointGraph {
  std::vector<int64_t> offset;
  std::vector<int32_t> list;
};

PointGraph BuildPointGraph(int64_t point_count, std::span<const Triangle> triangles) {
  std::vector<std::vector<int32_t>> lists(point_count);
  for (const Triangle& t : triangles) {
    for (int k = 0; k < 3; ++k) {
      lists[t[k]].push_back(t[(k + 1) % 3]);
      lists[t[k]].push_back(t[(k + 2) % 3]);
    }
  }
  PointGraph g;
  g.offset.assign(point_count + 1, 0);
  for (int64_t p = 0; p < point_count; ++p) {
    std::sort(lists[p].begin(), lists[p].end());
    lists[p].erase(std::unique(lists[p].begin(), lists[p].end()), lists[p].end());
    g.offset[p + 1] = g.offset[p] + static_cast<int64_t>(lists[p].size());
    g.list.insert(g.list.end(), lists[p].begin(), lists[p].end());
  }
  return g;
}

// Version 2's model choices (the block's flags; the encoder tries them all).
enum class EscapeBaseKind : uint8_t {
  kLatestNeighbour = 0,  // the latest visited neighbour's label + 1 (version 1's)
  kParallelogram = 1,    // the first label parallelogram (else as above)
  kMedianNeighbour = 2,  // the lower median of the visited neighbours' labels
  // The lower median over visited neighbours n of orig(n) + g . (p(d) - p(n)), g the label's
  // gradient in space (least squares over the mesh's edges, sent in the block): orders that
  // sweep the model along a direction (slice by slice) predict better with it.
  kGradientMedian = 3,
};
struct VertexModelChoice {
  bool parallelograms_first = false;
  EscapeBaseKind base = EscapeBaseKind::kLatestNeighbour;
};

struct VertexModels {
  // [no visited neighbour, at most 2 candidates, more][the previous point: escaped, the first
  // candidate, a later one]
  std::array<std::array<std::array<BinModel, kVertexCandidates + 1>, 3>, 3> index;
  // Version 2, after a hit flag (hit): [a label parallelogram exists][as above].
  std::array<std::array<std::array<std::array<BinModel, kVertexCandidates + 1>, 3>, 3>, 2> index2;
  std::array<std::array<std::array<BinModel, 3>, 3>, 2> hit;
  ClassCoder escape;
  BinModel copy{0.05};  // the point is a split copy of a vertex already seen
  ClassCoder copy_rank;
};

// Version 2's extra context: the triangles around each point, and the model the encoder chose
// (the block's flags).
struct PointTriangles {
  std::span<const Triangle> triangles;
  IncidentTriangles incident;
  VertexModelChoice choice;
  std::span<const float> positions;  // the decoded points' (point_count * 3)
  std::array<float, 3> gradient{};   // kGradientMedian's g, labels per unit length
};

// The label parallelograms of point d (version 2): for each triangle (d, a, b) whose other
// points are visited, and the triangle across edge (a, b) with a visited third point c, the
// label orig(a) + orig(b) - orig(c). Input orders that number rows or patches regularly (grids,
// scanned meshes) make it exact where orig(neighbour) +- 1 is not.
void LabelParallelograms(const PointTriangles& pt, int64_t d, std::span<const int32_t> orig,
                         std::vector<int64_t>& out) {
  out.clear();
  for (int64_t i = pt.incident.offset[d]; i < pt.incident.offset[d + 1]; ++i) {
    const Triangle& t = pt.triangles[pt.incident.list[i]];
    const int r = t[0] == d ? 0 : (t[1] == d ? 1 : 2);
    const int32_t a = t[(r + 1) % 3], b = t[(r + 2) % 3];
    if (a >= d || b >= d) continue;
    for (int64_t k = pt.incident.offset[a]; k < pt.incident.offset[a + 1]; ++k) {
      const int32_t other = pt.incident.list[k];
      if (other == pt.incident.list[i]) continue;
      const Triangle& u = pt.triangles[other];
      int32_t c = -1;
      bool has_b = false;
      for (const int32_t x : u) {
        if (x == b) has_b = true;
        if (x != a && x != b) c = x;
      }
      if (!has_b || c < 0 || c >= d) continue;
      const int64_t p = int64_t{orig[a]} + orig[b] - orig[c];
      if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
    }
  }
}

// The label the escape ranks against: v1's latest visited neighbour + 1, or version 2's choice.
int64_t EscapeBase(const PointGraph& graph, int64_t d, std::span<const int32_t> orig,
                   int64_t latest, std::span<const int64_t> parallelograms,
                   const PointTriangles* triangles, std::vector<int64_t>& scratch) {
  const int64_t v1 = latest >= 0 ? orig[latest] + 1 : (d > 0 ? orig[d - 1] + 1 : 0);
  if (!triangles || triangles->choice.base == EscapeBaseKind::kLatestNeighbour) return v1;
  if (triangles->choice.base == EscapeBaseKind::kParallelogram)
    return parallelograms.empty() ? v1 : parallelograms.front();
  scratch.clear();  // kMedianNeighbour, kGradientMedian: the lower median of the predictions
  const bool gradient = triangles->choice.base == EscapeBaseKind::kGradientMedian;
  const float* p = triangles->positions.data();
  const std::array<float, 3>& g = triangles->gradient;
  for (int64_t i = graph.offset[d]; i < graph.offset[d + 1]; ++i) {
    const int64_t m = graph.list[i];
    if (m >= d) continue;
    int64_t label = orig[m];
    if (gradient) {
      const double step = double(g[0]) * (p[d * 3] - p[m * 3]) +
                          double(g[1]) * (p[d * 3 + 1] - p[m * 3 + 1]) +
                          double(g[2]) * (p[d * 3 + 2] - p[m * 3 + 2]);
      label += std::llround(std::clamp(step, -double(INT32_MAX), double(INT32_MAX)));
    }
    scratch.push_back(label);
  }
  if (scratch.empty()) return v1;
  const auto middle = scratch.begin() + (scratch.size() - 1) / 2;
  std::nth_element(scratch.begin(), middle, scratch.end());
  return *middle;
}

// The input vertex (label) of every point (orig: filled by the encoder, produced by the
// decoder). With more points than labels (edgebreaker split vertices) each point first says
// whether it repeats a label already seen, then names it by its rank among those.
// `triangles` null: version 1 (variant 2); else version 2 (variant 4), which sends a hit flag
// before the candidate index, may put the label parallelograms before the neighbours' +-1, and
// escapes relative to the chosen base. (Parallelograms after them, or the smallest free label
// as a candidate, made every shared sequence's stream larger.)
template <class Io>
Status CodeVertexMap(Io& io, const PointGraph& graph, const PointTriangles* triangles, int64_t n,
                     std::vector<int32_t>& orig) {
  const int64_t points = static_cast<int64_t>(orig.size());
  RankSet free_labels(n), taken_labels(n, false);
  std::vector<uint8_t> taken(n, 0);
  VertexModels models;
  std::vector<int64_t> candidates, parallelograms, scratch;
  int state = 0;
  auto add = [&](int64_t c) {
    if (c >= 0 && c < n && !taken[c] && candidates.size() < kVertexCandidates &&
        std::find(candidates.begin(), candidates.end(), c) == candidates.end()) {
      candidates.push_back(c);
    }
  };
  for (int64_t d = 0; d < points; ++d) {
    int64_t latest = -1;  // latest visited neighbour (the list is sorted: the last one < d)
    candidates.clear();
    parallelograms.clear();
    if (triangles) LabelParallelograms(*triangles, d, orig, parallelograms);
    const bool parallelograms_first = triangles && triangles->choice.parallelograms_first;
    if (parallelograms_first)
      for (const int64_t p : parallelograms) add(p);
    for (int64_t i = graph.offset[d + 1] - 1; i >= graph.offset[d]; --i) {
      const int32_t m = graph.list[i];
      if (m >= d) continue;
      if (latest < 0) latest = m;
      add(int64_t{orig[m]} + 1);
      add(int64_t{orig[m]} - 1);
    }
    const int64_t base = std::clamp<int64_t>(
        EscapeBase(graph, d, orig, latest, parallelograms, triangles, scratch), 0, n - 1);
    if (points > n && io.Bit(Io::kEncoding && taken[orig[d]] ? 1 : 0, models.copy)) {
      const int64_t o = CodeRanked(io, models.copy_rank, taken_labels, base, orig[d]);
      if (io.failed() || o < 0) {
        return CorruptDataError("key frame: vertex order is invalid at decoded vertex " +
                                std::to_string(d));
      }
      orig[d] = static_cast<int32_t>(o);
      continue;
    }
    size_t wanted = candidates.size();
    if constexpr (Io::kEncoding) {
      wanted = std::find(candidates.begin(), candidates.end(), orig[d]) - candidates.begin();
    }
    const int count_class = latest < 0 ? 0 : (candidates.size() <= 2 ? 1 : 2);
    size_t index = 0;
    if (!triangles) {
      index = CodeIndex(io, models.index[count_class][state], candidates.size() + 1, wanted);
    } else if (!candidates.empty()) {
      // Version 2: a hit flag first, so that escapes do not pay one bin per candidate.
      const int has_parallelogram = parallelograms.empty() ? 0 : 1;
      const bool hit = io.Bit(wanted < candidates.size() ? 1 : 0,
                              models.hit[has_parallelogram][count_class][state]) != 0;
      index = hit ? CodeIndex(io, models.index2[has_parallelogram][count_class][state],
                              candidates.size(), wanted)
                  : candidates.size();
    }
    state = index >= candidates.size() ? 0 : (index == 0 ? 1 : 2);
    const int64_t o = index < candidates.size()
                          ? candidates[index]
                          : CodeRanked(io, models.escape, free_labels, base, orig[d]);
    if (io.failed() || o < 0 || taken[o]) {
      return CorruptDataError("key frame: vertex order is invalid at decoded vertex " +
                              std::to_string(d));
    }
    orig[d] = static_cast<int32_t>(o);
    taken[o] = 1;
    free_labels.Remove(o);
    taken_labels.Add(o);
  }
  if (free_labels.size() != 0)
    return CorruptDataError("key frame: vertex order does not cover every vertex");
  return Status::Ok();
}

// Triangles sharing an edge with each triangle (CSR, by edge, then by triangle index).
struct TriangleGraph {
  std::vector<int64_t> offset;
  std::vector<int32_t> list;
};

TriangleGraph BuildTriangleGraph(std::span<const Triangle> mapped,
                                 const IncidentTriangles& incident) {
  TriangleGraph g;
  g.offset.assign(mapped.size() + 1, 0);
  for (size_t j = 0; j < mapped.size(); ++j) {
    for (int k = 0; k < 3; ++k) {
      const int32_t u = mapped[j][k], v = mapped[j][(k + 1) % 3];
      for (int64_t i = incident.offset[u]; i < incident.offset[u + 1]; ++i) {
        const int32_t other = incident.list[i];
        const Triangle& t = mapped[other];
        if (other != static_cast<int32_t>(j) && (t[0] == v || t[1] == v || t[2] == v))
          g.list.push_back(other);
      }
    }
    g.offset[j + 1] = static_cast<int64_t>(g.list.size());
  }
  return g;
}

struct TriangleModels {
  // [at most 3 candidates, more][the previous triangle: escaped, the first candidate, a later one]
  std::array<std::array<std::array<BinModel, kTriangleCandidates + 1>, 3>, 2> index;
  std::array<BinModel, kCornerCandidates + 1> corner_index;
  // [shares the previous first corner][the previous triangle: as for index]
  std::array<std::array<std::array<BinModel, 2>, 3>, 2> rotation;
  ClassCoder corner;
  UnsignedCoder local{8, 0};
};

struct TriangleWalk {
  std::span<const Triangle> mapped;
  const IncidentTriangles& incident;
  const TriangleGraph& graph;
  std::vector<uint8_t> used;
  std::vector<int32_t> remaining;  // unused triangles around each vertex
  RankSet open;                    // vertices with remaining > 0
  std::vector<int32_t> chosen;     // decoded triangle of each input triangle so far
};

void CollectTriangleCandidates(const TriangleWalk& w, size_t t, std::vector<int32_t>& out) {
  out.clear();
  for (int back = 1; back <= kRecentTriangles && static_cast<size_t>(back) <= t; ++back) {
    const int32_t j = w.chosen[t - back];
    for (int64_t i = w.graph.offset[j]; i < w.graph.offset[j + 1]; ++i) {
      const int32_t c = w.graph.list[i];
      if (!w.used[c] && std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
      if (out.size() == kTriangleCandidates) return;
    }
  }
}

// Corners of `t` in predicted order of being the first: the previous first corner, the
// previous triangle's other corners, then the rest; ties by label.
std::array<int32_t, 3> PredictedCorners(const Triangle& t, const Triangle* previous) {
  auto priority = [&](int32_t v) {
    if (!previous) return 2;
    if (v == (*previous)[0]) return 0;
    return v == (*previous)[1] || v == (*previous)[2] ? 1 : 2;
  };
  std::array<int32_t, 3> c = t;
  std::sort(c.begin(), c.end(), [&](int32_t a, int32_t b) {
    return priority(a) != priority(b) ? priority(a) < priority(b) : a < b;
  });
  return c;
}

// The escape: first corner a (one of the corners of the `recent` input triangles, latest first,
// that still have unused triangles, or else a signed rank among all such vertices relative to
// the previous first corner), then the triangle's rank among the unused ones around a.
template <class Io>
int32_t CodeEscapedTriangle(Io& io, TriangleWalk& w, TriangleModels& m,
                            std::span<const Triangle> recent, const Triangle& wanted,
                            int32_t wanted_j, int32_t* corner) {
  std::array<int32_t, kCornerCandidates> candidates;
  size_t count = 0;
  for (size_t r = recent.size(); r-- > 0 && count < kCornerCandidates;) {
    for (const int32_t v : recent[r]) {
      if (w.remaining[v] > 0 && count < kCornerCandidates &&
          std::find(candidates.begin(), candidates.begin() + count, v) ==
              candidates.begin() + count) {
        candidates[count++] = v;
      }
    }
  }
  const size_t wanted_index =
      std::find(candidates.begin(), candidates.begin() + count, wanted[0]) - candidates.begin();
  const size_t index = CodeIndex(io, m.corner_index, count + 1, wanted_index);
  const int32_t previous_corner = recent.empty() ? 0 : recent.back()[0];
  const int64_t a = index < count ? candidates[index]
                                  : CodeRanked(io, m.corner, w.open, previous_corner, wanted[0]);
  if (a < 0) return -1;
  uint64_t local = 0;
  if constexpr (Io::kEncoding) {
    for (int64_t i = w.incident.offset[a]; w.incident.list[i] != wanted_j; ++i)
      local += w.used[w.incident.list[i]] ? 0 : 1;
  }
  local = io.Unsigned(local, m.local);
  *corner = static_cast<int32_t>(a);
  for (int64_t i = w.incident.offset[a]; i < w.incident.offset[a + 1]; ++i) {
    if (!w.used[w.incident.list[i]] && local-- == 0) return w.incident.list[i];
  }
  return -1;
}

// The input triangles in order and rotation (`input`: read by the encoder, written by the
// decoder; `wanted_of_input`: the encoder's match of input to decoded triangles).
template <class Io>
Status CodeTriangleOrder(Io& io, TriangleWalk& w, std::span<const int32_t> wanted_of_input,
                         std::vector<Triangle>& input) {
  TriangleModels m;
  std::vector<int32_t> candidates;
  int state = 0;
  for (size_t t = 0; t < input.size(); ++t) {
    CollectTriangleCandidates(w, t, candidates);
    const int32_t wanted_j = Io::kEncoding ? wanted_of_input[t] : -1;
    const size_t wanted =
        std::find(candidates.begin(), candidates.end(), wanted_j) - candidates.begin();
    const size_t index = CodeIndex(io, m.index[candidates.size() <= 3 ? 0 : 1][state],
                                   candidates.size() + 1, wanted);
    const int previous_state = state;
    state = index >= candidates.size() ? 0 : (index == 0 ? 1 : 2);
    const Triangle* previous = t > 0 ? &input[t - 1] : nullptr;
    int32_t j = -1, a = -1;
    if (index < candidates.size()) {
      j = candidates[index];
      const std::array<int32_t, 3> order = PredictedCorners(w.mapped[j], previous);
      const bool shares =
          previous && std::find(order.begin(), order.end(), (*previous)[0]) != order.end();
      const size_t rank =
          std::find(order.begin(), order.end(), Io::kEncoding ? input[t][0] : -1) - order.begin();
      a = order[std::min<size_t>(CodeIndex(io, m.rotation[shares ? 1 : 0][previous_state], 3, rank),
                                 2)];
    } else {
      const size_t first = t > kRecentTriangles ? t - kRecentTriangles : 0;
      j = CodeEscapedTriangle(io, w, m, std::span<const Triangle>(input).subspan(first, t - first),
                              Io::kEncoding ? input[t] : Triangle{}, wanted_j, &a);
    }
    if (io.failed() || j < 0 || w.used[j]) {
      return CorruptDataError("key frame: triangle order is invalid at triangle " +
                              std::to_string(t));
    }
    const Triangle rotated = StartingAt(w.mapped[j], a);
    if constexpr (Io::kEncoding) {
      if (rotated != input[t]) return InternalError("key frame: triangle order does not match");
    } else {
      input[t] = rotated;
    }
    w.used[j] = 1;
    w.chosen.push_back(j);
    for (const int32_t v : w.mapped[j]) {
      if (--w.remaining[v] == 0) w.open.Remove(v);
    }
  }
  return Status::Ok();
}

struct TriangleSetup {
  IncidentTriangles incident;
  TriangleGraph graph;
};

StatusOr<TriangleSetup> SetUpTriangles(std::span<const Triangle> mapped, int64_t vertex_count) {
  TriangleSetup s;
  if (!BuildIncidentTriangles(vertex_count, mapped, &s.incident, kMaxContextIncidentTriangles)) {
    return UnsupportedError("key frame: a vertex has more than " +
                            std::to_string(kMaxContextIncidentTriangles) + " triangles");
  }
  s.graph = BuildTriangleGraph(mapped, s.incident);
  return s;
}

TriangleWalk StartWalk(std::span<const Triangle> mapped, const TriangleSetup& s,
                       int64_t vertex_count) {
  TriangleWalk w{mapped,
                 s.incident,
                 s.graph,
                 std::vector<uint8_t>(mapped.size(), 0),
                 std::vector<int32_t>(vertex_count, 0),
                 RankSet(vertex_count),
                 {}};
  for (int64_t v = 0; v < vertex_count; ++v) {
    w.remaining[v] = static_cast<int32_t>(s.incident.offset[v + 1] - s.incident.offset[v]);
    if (w.remaining[v] == 0) w.open.Remove(v);
  }
  w.chosen.reserve(mapped.size());
  return w;
}

// Version 2's point triangles; kUnsupported past the candidate scans' bound.
StatusOr<PointTriangles> SetUpPointTriangles(const DracoArrays& decoded) {
  PointTriangles pt{decoded.triangles, {}, {}, decoded.positions, {}};
  if (!BuildIncidentTriangles(decoded.point_count, decoded.triangles, &pt.incident,
                              kMaxContextIncidentTriangles)) {
    return UnsupportedError("key frame: a point has more than " +
                            std::to_string(kMaxContextIncidentTriangles) + " triangles");
  }
  return pt;
}

constexpr uint8_t kTriangleOrderFollows = 1;
constexpr uint8_t kParallelogramsFirst = 2;
constexpr int kBaseShift = 2;  // bits 2-3: EscapeBaseKind
constexpr uint8_t kKnownFlags = 0x0f;

// kGradientMedian's g: the least-squares solution of g . (p(u) - p(v)) = orig(u) - orig(v) over
// the edges (u, v) of the decoded mesh; zero where the system is singular.
std::array<float, 3> LabelGradient(const DracoArrays& decoded) {
  std::array<std::array<double, 3>, 3> a{};
  std::array<double, 3> b{};
  const float* p = decoded.positions.data();
  for (const Triangle& t : decoded.triangles) {
    for (int k = 0; k < 3; ++k) {
      const int32_t u = t[k], v = t[(k + 1) % 3];
      const double dl = double(decoded.tags[u]) - decoded.tags[v];
      const double dp[3] = {double(p[u * 3]) - p[v * 3], double(p[u * 3 + 1]) - p[v * 3 + 1],
                            double(p[u * 3 + 2]) - p[v * 3 + 2]};
      for (int i = 0; i < 3; ++i) {
        b[i] += dl * dp[i];
        for (int j = 0; j < 3; ++j) a[i][j] += dp[i] * dp[j];
      }
    }
  }
  // Cramer's rule on the 3x3 normal equations.
  auto det = [](const std::array<std::array<double, 3>, 3>& m) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double d = det(a);
  std::array<float, 3> g{};
  if (!(std::abs(d) > 1e-300)) return g;
  for (int c = 0; c < 3; ++c) {
    auto m = a;
    for (int r = 0; r < 3; ++r) m[r][c] = b[r];
    const double value = det(m) / d;
    g[c] = std::isfinite(value) ? static_cast<float>(std::clamp(value, -1e12, 1e12)) : 0.0f;
  }
  return g;
}

uint8_t Flags(bool triangle_order, const VertexModelChoice& choice) {
  return static_cast<uint8_t>((triangle_order ? kTriangleOrderFollows : 0) |
                              (choice.parallelograms_first ? kParallelogramsFirst : 0) |
                              (static_cast<int>(choice.base) << kBaseShift));
}

// Variant 4's flags byte and, for the gradient base, the gradient after it, as read (the
// decoder validates them).
struct OrderHeader {
  uint8_t flags = 0;
  VertexModelChoice choice;
  std::array<float, 3> gradient{};
  bool triangle_order() const { return (flags & kTriangleOrderFollows) != 0; }
};

StatusOr<OrderHeader> ReadOrderHeader(ByteReader& reader) {
  OrderHeader h;
  FAMC_ASSIGN_OR_RETURN(h.flags, reader.GetU8());
  h.choice = {(h.flags & kParallelogramsFirst) != 0,
              static_cast<EscapeBaseKind>((h.flags >> kBaseShift) & 3)};
  if (h.choice.base == EscapeBaseKind::kGradientMedian) {
    for (float& g : h.gradient) {
      FAMC_ASSIGN_OR_RETURN(const uint32_t bits, reader.GetU32());
      g = std::bit_cast<float>(bits);
    }
  }
  return h;
}

// Both versions' encoder: `version2` writes variant 4's block (flags byte, version 2 vertex
// coder), where `input` empty means the triangle order is not sent.
StatusOr<std::vector<uint8_t>> EncodeOrderBlock(const DracoArrays& decoded, int32_t vertex_count,
                                                std::span<const Triangle> input, bool version2,
                                                ContextOrderSizes* sizes) {
  if (decoded.tags.size() != static_cast<size_t>(decoded.point_count))
    return InternalError("key frame: a point without its input vertex");
  const PointGraph graph = BuildPointGraph(decoded.point_count, decoded.triangles);
  std::optional<PointTriangles> point_triangles;
  std::vector<uint8_t> vertex_bytes;
  if (version2) {  // every model choice; the smallest stream is kept
    FAMC_ASSIGN_OR_RETURN(point_triangles, SetUpPointTriangles(decoded));
    VertexModelChoice best;
    point_triangles->gradient = LabelGradient(decoded);
    for (const bool first : {false, true}) {
      for (const EscapeBaseKind base :
           {EscapeBaseKind::kLatestNeighbour, EscapeBaseKind::kParallelogram,
            EscapeBaseKind::kMedianNeighbour, EscapeBaseKind::kGradientMedian}) {
        point_triangles->choice = {first, base};
        EncoderIo io;
        std::vector<int32_t> orig = decoded.tags;
        FAMC_RETURN_IF_ERROR(CodeVertexMap(io, graph, &*point_triangles, vertex_count, orig));
        std::vector<uint8_t> bytes = io.coder.Finish();
        if (vertex_bytes.empty() || bytes.size() < vertex_bytes.size()) {
          vertex_bytes = std::move(bytes);
          best = point_triangles->choice;
        }
      }
    }
    point_triangles->choice = best;
  } else {
    EncoderIo vertex_io;
    std::vector<int32_t> orig = decoded.tags;
    FAMC_RETURN_IF_ERROR(CodeVertexMap(vertex_io, graph, nullptr, vertex_count, orig));
    vertex_bytes = vertex_io.coder.Finish();
  }
  std::vector<uint8_t> triangle_bytes;
  if (!input.empty()) {
    const std::vector<Triangle> mapped = Relabelled(decoded.triangles, decoded.tags);
    FAMC_ASSIGN_OR_RETURN(const std::vector<int32_t> wanted, MatchInputTriangles(mapped, input));
    FAMC_ASSIGN_OR_RETURN(const TriangleSetup setup, SetUpTriangles(mapped, vertex_count));
    TriangleWalk walk = StartWalk(mapped, setup, vertex_count);
    EncoderIo triangle_io;
    std::vector<Triangle> input_copy(input.begin(), input.end());
    FAMC_RETURN_IF_ERROR(CodeTriangleOrder(triangle_io, walk, wanted, input_copy));
    triangle_bytes = triangle_io.coder.Finish();
  }
  ByteWriter writer;
  writer.PutVarint(static_cast<uint64_t>(decoded.point_count));
  if (version2) writer.PutU8(Flags(!input.empty(), point_triangles->choice));
  if (version2 && point_triangles->choice.base == EscapeBaseKind::kGradientMedian) {
    for (const float g : point_triangles->gradient) writer.PutU32(std::bit_cast<uint32_t>(g));
  }
  writer.PutVarint(vertex_bytes.size());
  writer.PutBytes(vertex_bytes);
  if (sizes) sizes->vertex_bytes = static_cast<int64_t>(writer.size());
  writer.PutBytes(triangle_bytes);
  if (sizes) sizes->triangle_bytes = static_cast<int64_t>(triangle_bytes.size());
  if (sizes) sizes->triangle_order = !input.empty();
  return writer.Take();
}

StatusOr<ContextOrderSizes> PeekOrderBlockSizes(std::span<const uint8_t> block, bool version2) {
  ByteReader reader(block, "key frame order");
  FAMC_RETURN_IF_ERROR(reader.GetVarint().status());
  ContextOrderSizes sizes;
  if (version2) {
    FAMC_ASSIGN_OR_RETURN(const OrderHeader header, ReadOrderHeader(reader));
    sizes.triangle_order = header.triangle_order();
  }
  FAMC_ASSIGN_OR_RETURN(const uint64_t vertex_size, reader.GetVarint());
  if (vertex_size > reader.remaining())
    return reader.Error("vertex stream claims " + std::to_string(vertex_size) + " bytes");
  sizes.vertex_bytes = static_cast<int64_t>(reader.offset() + vertex_size);
  sizes.triangle_bytes = static_cast<int64_t>(block.size()) - sizes.vertex_bytes;
  return sizes;
}

// Both versions' decoder; `block` starts after the point count.
Status DecodeOrderBlock(std::span<const uint8_t> block, const DracoArrays& decoded, bool version2,
                        DecodedKeyFrame& out) {
  const int64_t vertex_count = out.vertex_count;
  ByteReader reader(block, "key frame order");
  bool triangle_order = true;
  std::optional<PointTriangles> point_triangles;
  if (version2) {
    FAMC_ASSIGN_OR_RETURN(const OrderHeader header, ReadOrderHeader(reader));
    if ((header.flags & ~kKnownFlags) != 0)
      return CorruptDataError("key frame: unknown order flags " + std::to_string(header.flags));
    for (const float g : header.gradient) {
      if (!std::isfinite(g) || std::abs(g) > 1e12f)
        return CorruptDataError("key frame: the label gradient is not a finite value");
    }
    triangle_order = header.triangle_order();
    auto pt = SetUpPointTriangles(decoded);
    if (!pt.ok()) return CorruptDataError(pt.status().message());
    point_triangles = std::move(pt).value();
    point_triangles->choice = header.choice;
    point_triangles->gradient = header.gradient;
  }
  FAMC_ASSIGN_OR_RETURN(const uint64_t vertex_size, reader.GetVarint());
  if (vertex_size > reader.remaining())
    return reader.Error("vertex stream claims " + std::to_string(vertex_size) + " bytes");
  FAMC_ASSIGN_OR_RETURN(const std::span<const uint8_t> vertex_bytes, reader.GetBytes(vertex_size));
  DecoderIo vertex_io{BinDecoder(vertex_bytes)};
  std::vector<int32_t> orig(decoded.point_count, -1);
  FAMC_RETURN_IF_ERROR(
      CodeVertexMap(vertex_io, BuildPointGraph(decoded.point_count, decoded.triangles),
                    point_triangles ? &*point_triangles : nullptr, vertex_count, orig));
  std::vector<Triangle> mapped = Relabelled(decoded.triangles, orig);
  if (triangle_order) {
    auto setup = SetUpTriangles(mapped, vertex_count);
    if (!setup.ok()) return CorruptDataError(setup.status().message());
    TriangleWalk walk = StartWalk(mapped, *setup, vertex_count);
    DecoderIo triangle_io{BinDecoder(block.subspan(reader.offset()))};
    out.triangles.assign(mapped.size(), Triangle{});
    FAMC_RETURN_IF_ERROR(CodeTriangleOrder(triangle_io, walk, {}, out.triangles));
  } else {
    if (!reader.at_end())
      return CorruptDataError("key frame: bytes after the vertex order of a codec triangle order");
    for (size_t j = 0; j < mapped.size(); ++j) {
      const Triangle& t = mapped[j];
      if (IsDegenerate(t))
        return CorruptDataError("key frame: vertex order makes triangle " + std::to_string(j) +
                                " degenerate");
    }
    out.triangles = std::move(mapped);
  }
  out.positions.assign(static_cast<size_t>(vertex_count) * 3, 0.0f);
  for (int64_t d = 0; d < decoded.point_count; ++d) {
    std::memcpy(&out.positions[static_cast<size_t>(orig[d]) * 3], &decoded.positions[d * 3],
                sizeof(float) * 3);
  }
  return Status::Ok();
}

}  // namespace

StatusOr<std::vector<uint8_t>> EncodeContextOrder(const DracoArrays& decoded, int32_t vertex_count,
                                                  std::span<const Triangle> input,
                                                  ContextOrderSizes* sizes) {
  return EncodeOrderBlock(decoded, vertex_count, input, false, sizes);
}

StatusOr<ContextOrderSizes> PeekContextOrderSizes(std::span<const uint8_t> block) {
  return PeekOrderBlockSizes(block, false);
}

Status DecodeContextOrder(std::span<const uint8_t> block, const DracoArrays& decoded,
                          DecodedKeyFrame& out) {
  return DecodeOrderBlock(block, decoded, false, out);
}

StatusOr<std::vector<uint8_t>> EncodeVertexOrder(const DracoArrays& decoded, int32_t vertex_count,
                                                 std::span<const Triangle> input,
                                                 bool keep_triangle_order,
                                                 ContextOrderSizes* sizes) {
  return EncodeOrderBlock(decoded, vertex_count,
                          keep_triangle_order ? input : std::span<const Triangle>(), true, sizes);
}

StatusOr<ContextOrderSizes> PeekVertexOrderSizes(std::span<const uint8_t> block) {
  return PeekOrderBlockSizes(block, true);
}

Status DecodeVertexOrder(std::span<const uint8_t> block, const DracoArrays& decoded,
                         DecodedKeyFrame& out) {
  return DecodeOrderBlock(block, decoded, true, out);
}

}  // namespace famc
