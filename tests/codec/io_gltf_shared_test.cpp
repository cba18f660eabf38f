// The Khronos samples of ../shared/data/gltf: counts and frame rates, the key-time quirks of
// RiggedSimple (keys from 0.0417 s) and RiggedFigure (two keys), and frames computed by hand
// from the files' accessor values (JSON and base64 read here, Eigen for the geometry), not
// through the reader, compared with what the reader produces.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "famc/io.h"
#include "gltf_samples.h"
#include "test_data.h"

namespace famc {
namespace {
namespace fs = std::filesystem;

// Reads ../shared/data/gltf/NAME, sampled at `fps` (0: the key times).
StatusOr<Animation> ReadShared(const fs::path& dir, const std::string& name, double fps = 0) {
  ReadOptions options;
  options.frame_rate = fps;
  return ReadAnimation(dir / name, options);
}

class SharedGltfTest : public ::testing::TestWithParam<testing::KhronosGltf> {};

TEST_P(SharedGltfTest, CountsAndFrameRate) {
  FAMC_REQUIRE_SHARED_SEQUENCE(dir, "gltf");
  auto anim = ReadShared(dir, std::string(GetParam().stem) + ".gltf");
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  EXPECT_EQ(anim->vertex_count, GetParam().vertices);
  EXPECT_EQ(anim->frame_count, GetParam().frames);
  EXPECT_EQ(anim->triangles.size(), static_cast<size_t>(GetParam().triangles));
  EXPECT_DOUBLE_EQ(anim->frame_rate, GetParam().frame_rate);
  EXPECT_TRUE(anim->Validate().ok());
}

INSTANTIATE_TEST_SUITE_P(Khronos, SharedGltfTest, ::testing::ValuesIn(testing::kKhronosGltf),
                         [](const auto& info) { return std::string(info.param.stem); });

// ---- Reading the files by hand ----

std::vector<uint8_t> DecodeBase64(const std::string& text) {
  std::vector<uint8_t> out;
  uint32_t bits = 0;
  int count = 0;
  for (char c : text) {
    int v = -1;
    if (c >= 'A' && c <= 'Z')
      v = c - 'A';
    else if (c >= 'a' && c <= 'z')
      v = c - 'a' + 26;
    else if (c >= '0' && c <= '9')
      v = c - '0' + 52;
    else if (c == '+')
      v = 62;
    else if (c == '/')
      v = 63;
    if (v < 0) continue;
    bits = bits << 6 | static_cast<uint32_t>(v);
    if ((count += 6) >= 8) out.push_back(static_cast<uint8_t>(bits >> (count -= 8)));
  }
  return out;
}

struct HandFile {
  nlohmann::json doc;
  std::vector<std::vector<uint8_t>> buffers;

  explicit HandFile(const fs::path& file) {
    std::ifstream in(file);
    doc = nlohmann::json::parse(in);
    for (const auto& b : doc["buffers"]) {
      const std::string uri = b["uri"];
      buffers.push_back(DecodeBase64(uri.substr(uri.find(',') + 1)));
    }
  }
  // Accessor `i` as doubles (float, unsigned short or byte components; no sparse, no
  // normalization: these files use neither).
  std::vector<double> Accessor(int i) const {
    const auto& a = doc["accessors"][i];
    const auto& v = doc["bufferViews"][a["bufferView"].get<int>()];
    const std::string type = a["type"];
    const int n = type == "SCALAR" ? 1 : type == "VEC3" ? 3 : type == "VEC4" ? 4 : 16;
    const int ct = a["componentType"];
    const int size = ct == 5126 ? 4 : ct == 5123 ? 2 : 1;
    const int stride = v.value("byteStride", n * size);
    const uint8_t* base = buffers[v["buffer"].get<int>()].data() + v.value("byteOffset", 0) +
                          a.value("byteOffset", 0);
    std::vector<double> out;
    for (int e = 0; e < a["count"].get<int>(); ++e)
      for (int c = 0; c < n; ++c) {
        const uint8_t* p = base + e * stride + c * size;
        if (ct == 5126) {
          float f;
          std::memcpy(&f, p, 4);
          out.push_back(f);
        } else if (ct == 5123) {
          out.push_back(p[0] | p[1] << 8);
        } else {
          out.push_back(p[0]);
        }
      }
    return out;
  }
  Eigen::Matrix4d Matrix(const std::vector<double>& m, int k) const {
    Eigen::Matrix4d r;
    for (int c = 0; c < 16; ++c) r(c % 4, c / 4) = m[16 * k + c];  // column-major
    return r;
  }
};

// The interval [k, k + 1] of sorted `times` holding t, and the fraction s within it.
std::pair<int, double> Locate(const std::vector<double>& times, double t) {
  int k = 0;
  while (k + 2 < static_cast<int>(times.size()) && times[k + 1] <= t) ++k;
  return {k, (t - times[k]) / (times[k + 1] - times[k])};
}

Eigen::Quaterniond Quat(const std::vector<double>& v, int k) {
  return Eigen::Quaterniond(v[4 * k + 3], v[4 * k], v[4 * k + 1], v[4 * k + 2]);
}

// Linear blend skinning: sum of weight x joint matrix x position.
Eigen::Vector3d Skin(const HandFile& h, const std::vector<Eigen::Matrix4d>& joints, int v,
                     int position_acc, int joints_acc, int weights_acc) {
  const auto p = h.Accessor(position_acc), j = h.Accessor(joints_acc), w = h.Accessor(weights_acc);
  Eigen::Vector4d sum = Eigen::Vector4d::Zero();
  const Eigen::Vector4d x(p[3 * v], p[3 * v + 1], p[3 * v + 2], 1);
  for (int k = 0; k < 4; ++k) sum += w[4 * v + k] * (joints[static_cast<int>(j[4 * v + k])] * x);
  return sum.head<3>();
}

void ExpectVertex(const Animation& anim, int frame, int v, const Eigen::Vector3d& expected) {
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(anim.position(frame, v)[c], expected[c], 2e-6)
        << "frame " << frame << " vertex " << v;
}

TEST(GltfHandComputationTest, SimpleSkinBetweenKeysBySlerp) {
  FAMC_REQUIRE_SHARED_SEQUENCE(dir, "gltf");
  // At 3 fps, between the 2 fps keys, so that the rotation is interpolated.
  auto anim = ReadShared(dir, "SimpleSkin.gltf", 3);
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  ASSERT_EQ(anim->frame_count, 17);  // 0 .. 5.5 s at 3 fps
  const HandFile h(dir / "SimpleSkin.gltf");
  // Joints: node 1 (translation (0, 1, 0)), node 2 its child, rotated by animation channel 0.
  const auto times = h.Accessor(5), rotations = h.Accessor(6), ibm = h.Accessor(4);
  for (int frame : {1, 4, 8, 13, 16}) {
    const auto [k, s] = Locate(times, frame / 3.0);
    const Eigen::Quaterniond q = Quat(rotations, k).slerp(std::min(s, 1.0), Quat(rotations, k + 1));
    Eigen::Matrix4d node1 = Eigen::Matrix4d::Identity(), node2 = Eigen::Matrix4d::Identity();
    node1(1, 3) = 1;
    node2.topLeftCorner<3, 3>() = q.normalized().toRotationMatrix();
    const std::vector<Eigen::Matrix4d> joints = {node1 * h.Matrix(ibm, 0),
                                                 node1 * node2 * h.Matrix(ibm, 1)};
    for (int v : {0, 3, 6, 9}) ExpectVertex(*anim, frame, v, Skin(h, joints, v, 1, 2, 3));
  }
}

TEST(GltfHandComputationTest, SimpleMorphWeightsBetweenKeys) {
  FAMC_REQUIRE_SHARED_SEQUENCE(dir, "gltf");
  auto anim = ReadShared(dir, "SimpleMorph.gltf", 4);
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  ASSERT_EQ(anim->frame_count, 17);
  const HandFile h(dir / "SimpleMorph.gltf");
  const auto base = h.Accessor(1), t0 = h.Accessor(2), t1 = h.Accessor(3);
  const auto times = h.Accessor(4), weights = h.Accessor(5);
  for (int frame : {0, 3, 6, 10, 16}) {
    const auto [k, s] = Locate(times, frame / 4.0);
    const double w0 = weights[2 * k] + std::min(s, 1.0) * (weights[2 * k + 2] - weights[2 * k]);
    const double w1 =
        weights[2 * k + 1] + std::min(s, 1.0) * (weights[2 * k + 3] - weights[2 * k + 1]);
    for (int v = 0; v < 3; ++v) {
      Eigen::Vector3d p;
      for (int c = 0; c < 3; ++c) p[c] = base[3 * v + c] + w0 * t0[3 * v + c] + w1 * t1[3 * v + c];
      ExpectVertex(*anim, frame, v, p);
    }
  }
}

TEST(GltfHandComputationTest, RiggedSimpleAtItsKeysThroughTheNodeMatrices) {
  FAMC_REQUIRE_SHARED_SEQUENCE(dir, "gltf");
  auto anim = ReadShared(dir, "RiggedSimple.gltf");
  ASSERT_TRUE(anim.ok()) << anim.status().ToString();
  const HandFile h(dir / "RiggedSimple.gltf");
  auto node_matrix = [&](int n) {
    return h.Matrix(h.doc["nodes"][n]["matrix"].get<std::vector<double>>(), 0);
  };
  // Z_UP (0) > Armature (1) > Bone (3, matrix) > Bone.001 (4, animated TRS); the mesh node 2
  // under Armature is skinned, so its own transform does not apply.
  const Eigen::Matrix4d bone = node_matrix(0) * node_matrix(1) * node_matrix(3);
  const auto t = h.Accessor(6), r = h.Accessor(7), sc = h.Accessor(8), ibm = h.Accessor(9);
  for (int frame : {0, 17, 49}) {  // frame k is key k (the first key is at 0.0417 s)
    Eigen::Affine3d trs = Eigen::Translation3d(t[3 * frame], t[3 * frame + 1], t[3 * frame + 2]) *
                          Quat(r, frame).normalized() *
                          Eigen::Scaling(sc[3 * frame], sc[3 * frame + 1], sc[3 * frame + 2]);
    const std::vector<Eigen::Matrix4d> joints = {bone * h.Matrix(ibm, 0),
                                                 bone * trs.matrix() * h.Matrix(ibm, 1)};
    for (int v : {0, 40, 100, 159}) ExpectVertex(*anim, frame, v, Skin(h, joints, v, 3, 1, 4));
  }
}

TEST(GltfKeyTimeQuirksTest, RiggedSimpleStartsAtItsFirstKeyNotAtZero) {
  FAMC_REQUIRE_SHARED_SEQUENCE(dir, "gltf");
  auto keys = ReadShared(dir, "RiggedSimple.gltf");
  auto sampled = ReadShared(dir, "RiggedSimple.gltf", 24);
  ASSERT_TRUE(keys.ok() && sampled.ok()) << keys.status().ToString();
  // Keys 0.0417 .. 2.0833 s: sampling from t = 0 would add a 51st frame duplicating the first
  // pose; from t0 = 0.0417 both ways give the 50 key poses.
  ASSERT_EQ(keys->frame_count, 50);
  ASSERT_EQ(sampled->frame_count, 50);
  for (size_t i = 0; i < keys->positions.size(); i += 37)
    EXPECT_NEAR(keys->positions[i], sampled->positions[i], 1e-5) << i;
  const auto f0 = keys->frame(0), f25 = keys->frame(25);
  EXPECT_FALSE(std::equal(f0.begin(), f0.end(), f25.begin())) << "the bone moves";
}

TEST(GltfKeyTimeQuirksTest, RiggedFigureTwoKeysOrThirtyFps) {
  FAMC_REQUIRE_SHARED_SEQUENCE(dir, "gltf");
  auto keys = ReadShared(dir, "RiggedFigure.gltf");
  auto sampled = ReadShared(dir, "RiggedFigure.gltf", 30);
  ASSERT_TRUE(keys.ok() && sampled.ok()) << keys.status().ToString();
  // Every channel has keys at 0 and 1.25 s only: two frames at 0.8 fps, or 38 at 30 fps
  // (t = 0 .. 37/30 s, the last key's pose at 1.25 s falling between frames).
  EXPECT_EQ(keys->frame_count, 2);
  EXPECT_EQ(sampled->frame_count, 38);
  for (size_t i = 0; i < keys->frame(0).size(); i += 11)
    EXPECT_EQ(keys->frame(0)[i], sampled->frame(0)[i]) << i;
}

}  // namespace
}  // namespace famc
