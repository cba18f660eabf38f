// famc/io.h: reading and writing animations.
//
// Inputs (chosen by ReadAnimation from the path):
//   - a folder of per-frame meshes (.obj, .off or .ply; natural numeric sort of the names, so
//     2.obj comes before 10.obj); every frame must have the same connectivity;
//   - a single .obj/.off/.ply (a one-frame animation);
//   - a VRML97 .wrl with an IndexedFaceSet animated by a CoordinateInterpolator;
//   - a .pc2 or .mdd point cache, with connectivity from ReadOptions::mesh_path or, when that is
//     empty, from a sibling mesh with the same stem (X.pc2 -> X.obj, X.off, X.ply);
//   - a glTF 2.0 scene, .gltf (embedded or external buffers) or .glb, sampled at frame times (see
//     "glTF" below).
// Polygons are fan-triangulated (v0 v1 v2, v0 v2 v3, ...) without reordering vertices.
// Errors name the file and, where there is one, the line. Sizes beyond ReadOptions::limits
// (famc/limits.h) are refused before anything is allocated. All functions are thread-safe (no
// shared state).
//
// Details (implementation: codec/src/io/io_*.cpp, the project's own parsers, not OpenMesh, so that
// vertex order, duplicate positions and every face are kept exactly and errors carry line numbers):
//   - Vertices keep the file's order; duplicate positions stay separate vertices; OBJ negative
//     (relative) indices are supported; OBJ vt/vn/g/o/usemtl lines are ignored.
//   - Error messages read "FILE:LINE: what" (binary files: the byte offset). Faces are numbered
//     from 1; vertex indices are shown as written in the file (OBJ 1-based, OFF/PLY/VRML 0-based).
//     Codes: kNotFound (missing input, empty folder, no mesh for a point cache), kIoError
//     (unreadable), kParseError (malformed, non-finite, out of range, differing connectivity,
//     sizes not matching the file), kResourceExhausted (Limits), kUnsupported (.abc, unknown
//     extension), kCancelled.
//   - Folders: non-mesh files (README, .mtl, ...) and subfolders are ignored; frames are read by up
//     to 4 threads; the result and the error reported (the lowest-numbered failing frame) do not
//     depend on timing. frame_names holds the file names.
//   - Frame rate: mesh files and PC2 carry none, so Animation's default (25) stays; MDD uses
//     1 / (time[1] - time[0]); VRML (keys - 1) / TimeSensor.cycleInterval, else 0 (unknown).
//     ReadOptions::frame_rate > 0 overrides all of these.
//   - Progress: one report per frame read (folders, point caches) or sampled (glTF), or one at the
//     end (other single files), fractions increasing to 1, from the calling thread.
//   - glTF (through Debian's tinygltf; codec/src/io/gltf_*.cpp):
//     * Vertices: every triangle primitive of every mesh node of the scene (the default scene,
//       else scene 0, else all root nodes), nodes in depth-first pre-order (the scene's nodes in
//       order, each node's children in order), a node's primitives in order, each primitive's
//       POSITION accessor in order. Each primitive is its own set of vertices (a mesh used by
//       two nodes appears twice; nothing is welded), so primitives and meshes are connected
//       components. Static meshes are included with their pose in every frame.
//     * Triangles: indices of any unsigned type or none; TRIANGLE_STRIP and TRIANGLE_FAN are
//       triangulated (glTF 2.0 section 3.7.2.1; fans as v0 v(i+1) v(i+2)); triangles repeating a
//       vertex (strip joins) are dropped. POINTS and LINES modes are kUnsupported.
//     * Animation: ReadOptions::animation chooses it (an exact name, else an index; empty: the
//       first). Frame k is the k-th key time of the animation's channels when those are uniform
//       (every key within 0.1% of an interval, plus float rounding, of t0 + k * interval; the
//       frame rate is the key rate, snapped to 0.001 fps), else t0 + k / fps with fps =
//       ReadOptions::frame_rate or 30, up to the last key; t0 is the first key time
//       (RiggedSimple's keys start at 0.0417 s: frame 0 is that pose, not a clamped copy at
//       t = 0). frame_rate > 0 always samples at that rate. A file without animations is one
//       frame at 30 fps. Errors: "FILE: what", naming the mesh, primitive, node, accessor or
//       animation channel concerned.
//     * Evaluation: STEP, LINEAR (quaternion slerp) and CUBICSPLINE samplers, clamped outside
//       the keys; nodes' TRS or matrix; morph targets (base + sum weight_i * target_i, weights
//       from the node, else the mesh, else 0, animated by "weights" channels); skins by linear
//       blend skinning with JOINTS_0/WEIGHTS_0 and _1 (weights normalized to sum 1), joint
//       matrices world(joint) * inverseBindMatrix, and, as the spec requires, without the
//       skinned node's own transform; unskinned meshes move with their node's world matrix.
//       Positions are in the scene's world space.
//     * Refused: GLB with a wrong magic, version, total or chunk length; JSON nested deeper than
//       64; buffers, accessors, views, strides, sparse indices or vertex indices out of range;
//       non-finite values; non-increasing key times; node hierarchies with cycles or shared
//       children; required extensions other than KHR_mesh_quantization, KHR_materials_*,
//       KHR_texture_*, KHR_lights_punctual, EXT_texture_*; counts beyond the Limits (checked on
//       the declared sizes, before allocating). Images are never decoded.
//   - Writers: text floats use the shortest form that reads back bit-exactly (std::to_chars); PLY
//     is written as ascii; PC2 with startFrame 0 and sampleRate 1. Writers refuse an animation that
//     fails Animation::Validate() (kInvalidArgument) before writing anything. glTF: see
//     WriteGltf.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "famc/animation.h"
#include "famc/limits.h"
#include "famc/progress.h"
#include "famc/status.h"

namespace famc {

// The readers' former name for Limits (famc/limits.h); kept so that older code compiles.
using IoLimits = Limits;

struct ReadOptions {
  std::filesystem::path mesh_path;  // connectivity for .pc2/.mdd; empty: sibling with same stem
  double frame_rate = 0;            // > 0 overrides the file's frame rate; glTF: samples at it
  std::string animation;            // glTF: the animation's name or index; empty: the first
  Limits limits;                    // sizes beyond these are refused before anything is allocated
  ProgressContext progress;         // reports per frame read; cancellation is honoured
};

StatusOr<Animation> ReadAnimation(const std::filesystem::path& input,
                                  const ReadOptions& options = {});

enum class FrameFormat { kObj, kOff, kPly };
// Parses "obj", "off", "ply" (case-insensitive).
StatusOr<FrameFormat> ParseFrameFormat(const std::string& name);

struct WriteOptions {
  std::string base_name = "frame";  // folder output: BASE_0001.obj, ... (zero-padded, 1-based)
  ProgressContext progress;
};

// Writes one mesh file per frame into `folder` (created if missing). Each file is written to a
// temporary name and renamed, so an existing file is never left half-written.
Status WriteFrames(const Animation& animation, const std::filesystem::path& folder,
                   FrameFormat format, const WriteOptions& options = {});
// Writes frame `frame` (with the connectivity) as one mesh file; format from the extension.
Status WriteMeshFrame(const Animation& animation, int32_t frame, const std::filesystem::path& file);
// Writes a PC2 point cache (all frames); pair it with WriteMeshFrame(..., 0, X.obj).
Status WritePc2(const Animation& animation, const std::filesystem::path& file);

// glTF output: one mesh (the connectivity, the key frame as base POSITION), one morph target per
// later frame (target k - 1 = frame k - frame 0), and an animation "weights" channel with LINEAR
// keys at t = k / frame_rate (25 when the rate is 0) whose weights are all 0 at key 0 and
// exactly e_(k-1) at key k, so that a player shows exactly frame k at t = k / frame_rate and
// blends between frames. A one-frame animation is a static mesh. Vertex order is kept; indices
// are 16-bit when there are fewer than 65536 vertices, else 32-bit. Blender, three.js and F3D
// read it; mesh.extras.targetNames names the targets "frame_K".
enum class GltfMorphStorage {
  kDense,   // each target a full VEC3 accessor; the weights a dense frames x targets accessor
  kSparse,  // each target a sparse accessor listing only the vertices that differ from frame 0
            // (bit-exact), and the weights a sparse accessor: far smaller for long animations
};
struct GltfWriteOptions {
  bool binary = true;  // .glb; false: .gltf JSON with the buffer embedded as a base64 data URI
  GltfMorphStorage morph_storage = GltfMorphStorage::kDense;
  ProgressContext progress;  // one report per frame written; cancellation is honoured
};
// Writes `animation` as glTF to `file` (temporary file + rename). kInvalidArgument when the
// animation fails Validate(); kResourceExhausted when the buffer would exceed the 4 GiB a GLB
// can hold (use kSparse or fewer frames).
Status WriteGltf(const Animation& animation, const std::filesystem::path& file,
                 const GltfWriteOptions& options = {});

// Writes by the output's form: a .pc2 path writes X.pc2 plus the connectivity as X.obj beside
// it; .glb and .gltf write glTF (dense morph targets); a .obj/.off/.ply path with one frame
// writes that mesh; any other path is a folder of OBJ.
Status WriteAnimation(const Animation& animation, const std::filesystem::path& output);

}  // namespace famc
