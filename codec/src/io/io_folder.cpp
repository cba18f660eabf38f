// A folder of per-frame meshes: frame 0 fixes the connectivity; the other frames are parsed by a
// few threads and must match it. The result (and the error reported, that of the lowest-numbered
// failing frame) does not depend on thread timing.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <mutex>
#include <thread>

#include "io/io_mesh.h"
#include "io/natural_sort.h"

namespace famc::io {
namespace fs = std::filesystem;
namespace {

StatusOr<std::vector<fs::path>> ListFrameFiles(const fs::path& folder, const Limits& limits) {
  std::vector<fs::path> files;
  std::error_code ec;
  fs::directory_iterator it(folder, ec);
  if (ec) return IoError("cannot list folder " + folder.string() + ": " + ec.message());
  for (; it != fs::directory_iterator(); it.increment(ec)) {
    if (ec) return IoError("cannot list folder " + folder.string() + ": " + ec.message());
    std::error_code type_ec;
    if (!it->is_regular_file(type_ec) || !IsMeshExtension(it->path())) continue;
    files.push_back(it->path());
    if (static_cast<int64_t>(files.size()) > limits.max_frames)
      return LimitExceededError(folder.string(),
                                "at least " + std::to_string(files.size()) + " frame files",
                                limits.max_frames, "max_frames");
  }
  if (files.empty())
    return NotFoundError("folder " + folder.string() + " contains no .obj, .off or .ply frames");
  std::sort(files.begin(), files.end(), [](const fs::path& a, const fs::path& b) {
    return NaturalLess(a.filename().string(), b.filename().string());
  });
  return files;
}

// Same vertex count and the same triangles, in the same order, as the first frame.
Status CompareConnectivity(const fs::path& file, const MeshData& mesh, const fs::path& first_file,
                           const MeshData& first) {
  if (mesh.vertex_count != first.vertex_count)
    return ParseError(file.string() + ": has " + std::to_string(mesh.vertex_count) +
                      " vertices, but the first frame " + first_file.filename().string() + " has " +
                      std::to_string(first.vertex_count));
  const size_t common = std::min(mesh.triangles.size(), first.triangles.size());
  for (size_t t = 0; t < common; ++t) {
    if (mesh.triangles[t] == first.triangles[t]) continue;
    const int32_t face = mesh.triangle_face[t];
    return ParseError(Where(file, mesh.face_line[face]) + ": face " + std::to_string(face + 1) +
                      " differs from face " + std::to_string(first.triangle_face[t] + 1) +
                      " of the first frame " + first_file.filename().string() +
                      " (every frame must have the same connectivity)");
  }
  if (mesh.triangles.size() != first.triangles.size())
    return ParseError(file.string() + ": has " + std::to_string(mesh.triangles.size()) +
                      " triangles, but the first frame " + first_file.filename().string() +
                      " has " + std::to_string(first.triangles.size()));
  return Status::Ok();
}

// Frame f of `files` into `anim`, which already holds frame 0 (`first`).
Status ReadFrameInto(const std::vector<fs::path>& files, int32_t f, const MeshData& first,
                     const Limits& limits, Animation& anim) {
  FAMC_ASSIGN_OR_RETURN(const MeshData mesh, ReadMeshFile(files[f], limits));
  FAMC_RETURN_IF_ERROR(CompareConnectivity(files[f], mesh, files[0], first));
  std::memcpy(anim.position(f, 0), mesh.positions.data(), mesh.positions.size() * sizeof(float));
  return Status::Ok();
}

// Frames 1.. on up to four threads; this thread reports progress once per finished frame (never
// concurrently). Stops at the first failure; the error is that of the lowest failing frame.
Status ReadLaterFrames(const fs::path& folder, const std::vector<fs::path>& files,
                       const MeshData& first, const ReadOptions& options, Animation& anim) {
  const auto frames = static_cast<int32_t>(files.size());
  const ProgressContext& progress = options.progress;
  std::atomic<int32_t> next{1};
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::condition_variable done_changed;
  int32_t done = 1;
  int32_t failed_frame = frames;  // lowest failing frame so far
  Status failure;
  auto work = [&] {
    for (;;) {
      if (stop.load() || progress.cancelled()) return;
      const int32_t f = next.fetch_add(1);
      if (f >= frames) return;
      Status st = ReadFrameInto(files, f, first, options.limits, anim);
      std::lock_guard<std::mutex> lock(mutex);
      if (!st.ok()) {
        // Frames below f were all claimed before f, so they still finish: the minimum is stable.
        stop.store(true);
        if (f < failed_frame) {
          failed_frame = f;
          failure = std::move(st);
        }
      }
      ++done;
      done_changed.notify_one();
    }
  };
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const int workers = static_cast<int>(std::min<int64_t>({4, hardware, frames - 1}));
  std::vector<std::thread> threads;
  for (int i = 0; i < workers; ++i) threads.emplace_back(work);
  int32_t reported = 1;
  {
    std::unique_lock<std::mutex> lock(mutex);
    while (done < frames && !stop.load()) {
      done_changed.wait_for(lock, std::chrono::milliseconds(50));
      if (progress.cancelled()) break;
      const int32_t now = done;
      lock.unlock();
      for (; reported < now; ++reported)
        progress.Report(double(reported + 1) / frames, "reading frames");
      lock.lock();
    }
  }
  for (std::thread& t : threads) t.join();
  if (!failure.ok()) return failure;
  if (progress.cancelled() && done < frames)
    return CancelledError("reading " + folder.string() + " was cancelled");
  for (; reported < frames; ++reported)
    progress.Report(double(reported + 1) / frames, "reading frames");
  return Status::Ok();
}

}  // namespace

StatusOr<Animation> ReadFrameFolder(const fs::path& folder, const ReadOptions& options) {
  FAMC_ASSIGN_OR_RETURN(const std::vector<fs::path> files, ListFrameFiles(folder, options.limits));
  const auto frames = static_cast<int32_t>(files.size());
  const ProgressContext& progress = options.progress;
  if (progress.cancelled()) return CancelledError("reading " + folder.string() + " was cancelled");
  FAMC_ASSIGN_OR_RETURN(MeshData first, ReadMeshFile(files[0], options.limits));
  FAMC_RETURN_IF_ERROR(CheckAnimationSize(folder, frames, first.vertex_count, options.limits));

  Animation anim;
  anim.vertex_count = first.vertex_count;
  anim.frame_count = frames;
  anim.positions.resize(static_cast<size_t>(frames) * first.vertex_count * 3);
  std::copy(first.positions.begin(), first.positions.end(), anim.positions.begin());
  anim.frame_names.reserve(frames);
  for (const fs::path& f : files) anim.frame_names.push_back(f.filename().string());
  progress.Report(1.0 / frames, "reading frames");
  FAMC_RETURN_IF_ERROR(ReadLaterFrames(folder, files, first, options, anim));
  anim.triangles = std::move(first.triangles);
  return anim;
}

}  // namespace famc::io
