// ReadAnimation: chooses the reader from the input path.
#include <system_error>

#include "famc/io.h"
#include "io/gltf_document.h"
#include "io/gltf_reader.h"
#include "io/io_mesh.h"

namespace famc {
namespace fs = std::filesystem;
namespace {

// The connectivity of a point cache: options.mesh_path, or X.obj/.off/.ply beside X.pc2.
StatusOr<fs::path> FindCacheMesh(const fs::path& cache, const ReadOptions& options) {
  std::error_code ec;
  if (!options.mesh_path.empty()) {
    if (!fs::exists(options.mesh_path, ec))
      return NotFoundError("mesh file not found: " + options.mesh_path.string());
    return options.mesh_path;
  }
  for (const char* ext : {".obj", ".off", ".ply", ".OBJ", ".OFF", ".PLY"}) {
    fs::path candidate = cache;
    candidate.replace_extension(ext);
    if (fs::is_regular_file(candidate, ec)) return candidate;
  }
  fs::path stem = cache;
  stem.replace_extension();
  return NotFoundError(cache.string() +
                       " holds only positions; no connectivity found: pass a mesh "
                       "(ReadOptions::mesh_path, --mesh) or put " +
                       stem.filename().string() + ".obj, .off or .ply beside it");
}

StatusOr<Animation> ReadByForm(const fs::path& input, const ReadOptions& options) {
  std::error_code ec;
  const fs::file_status st = fs::status(input, ec);
  if (ec || !fs::exists(st)) return NotFoundError("input not found: " + input.string());
  if (fs::is_directory(st)) return io::ReadFrameFolder(input, options);
  const std::string ext = io::LowerExtension(input);
  if (ext == ".abc")
    return UnsupportedError(input.string() +
                            ": Alembic (.abc) is not supported; export the "
                            "animation as PC2 or MDD with an OBJ, or as a folder of OBJ frames");
  if (options.progress.cancelled())
    return CancelledError("reading " + input.string() + " was cancelled");
  if (io::IsMeshExtension(input)) {
    FAMC_ASSIGN_OR_RETURN(io::MeshData mesh, io::ReadMeshFile(input, options.limits));
    FAMC_RETURN_IF_ERROR(io::CheckAnimationSize(input, 1, mesh.vertex_count, options.limits));
    Animation anim;
    anim.vertex_count = mesh.vertex_count;
    anim.frame_count = 1;
    anim.triangles = std::move(mesh.triangles);
    anim.positions = std::move(mesh.positions);
    anim.frame_names = {input.filename().string()};
    options.progress.Report(1.0, "reading frames");
    return anim;
  }
  if (ext == ".wrl" || ext == ".vrml") {
    FAMC_ASSIGN_OR_RETURN(Animation anim, io::ReadWrl(input, options));
    options.progress.Report(1.0, "reading frames");
    return anim;
  }
  if (io::gltf::IsGltfExtension(input)) return io::gltf::ReadGltf(input, options);
  if (ext == ".pc2" || ext == ".mdd") {
    FAMC_ASSIGN_OR_RETURN(const fs::path mesh_file, FindCacheMesh(input, options));
    FAMC_ASSIGN_OR_RETURN(io::MeshData mesh, io::ReadMeshFile(mesh_file, options.limits));
    if (ext == ".pc2") return io::ReadPc2(input, std::move(mesh), mesh_file, options);
    return io::ReadMdd(input, std::move(mesh), mesh_file, options);
  }
  return UnsupportedError(
      input.string() + ": unknown input format '" + ext +
      "' (expected a folder of frames, .obj, .off, .ply, .wrl, .pc2, .mdd, .gltf or .glb)");
}

}  // namespace

StatusOr<Animation> ReadAnimation(const fs::path& input, const ReadOptions& options) {
  FAMC_ASSIGN_OR_RETURN(Animation anim, ReadByForm(input, options));
  if (options.frame_rate > 0) anim.frame_rate = options.frame_rate;
  fs::path named = input;
  if (!named.has_filename()) named = named.parent_path();  // "dir/" names the folder
  anim.name = fs::is_directory(input) ? named.filename().string() : named.stem().string();
  return anim;
}

}  // namespace famc
