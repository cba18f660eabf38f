#include "famc/widgets/decoded_export.h"

#include <algorithm>
#include <cctype>
#include <system_error>

#include "famc/animation.h"
#include "famc/file_util.h"
#include "famc/io.h"
#include "famc/widgets/encode_controller.h"

namespace famc::widgets {

namespace {

std::string LowerExtension(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

// True when writing `target` could overwrite `input` or a file inside the folder `input`.
bool TouchesInput(const std::filesystem::path& target, const std::filesystem::path& input) {
  if (input.empty()) return false;
  std::error_code error;
  const std::filesystem::path a = std::filesystem::weakly_canonical(target, error);
  if (error) return false;
  const std::filesystem::path b = std::filesystem::weakly_canonical(input, error);
  if (error) return false;
  if (a == b) return true;
  // A folder export into the input folder (or the input folder itself) would mix or overwrite
  // frames.
  return std::filesystem::is_directory(b, error) && a.parent_path() == b;
}

}  // namespace

DecodedExportFormat DecodedExportFormatForPath(const std::filesystem::path& path, bool ply_frames) {
  const std::string extension = LowerExtension(path);
  if (extension == ".famc") return DecodedExportFormat::kFamcStream;
  if (extension == ".pc2") return DecodedExportFormat::kPc2;
  if (extension == ".glb") return DecodedExportFormat::kGlb;
  if (extension == ".gltf") return DecodedExportFormat::kGltf;
  return ply_frames ? DecodedExportFormat::kPlyFrames : DecodedExportFormat::kObjFrames;
}

Status ExportDecoded(const EncodeOutcome& outcome, DecodedExportFormat format,
                     const std::filesystem::path& path, const std::filesystem::path& input) {
  if (path.empty()) return InvalidArgumentError("no output path given");
  if (TouchesInput(path, input)) {
    return InvalidArgumentError("refusing to write " + path.string() +
                                ": it would overwrite the input " + input.string());
  }
  if (format == DecodedExportFormat::kFamcStream) {
    if (outcome.bytes.empty()) return InvalidArgumentError("the encode result has no stream");
    return WriteFileAtomically(path, outcome.bytes);
  }
  if (outcome.decoded == nullptr) {
    return InvalidArgumentError("the encode result has no decoded animation");
  }
  switch (format) {
    case DecodedExportFormat::kPc2: {
      std::filesystem::path mesh = path;
      mesh.replace_extension(".obj");
      if (TouchesInput(mesh, input)) {
        return InvalidArgumentError("refusing to write " + mesh.string() +
                                    ": it would overwrite the input " + input.string());
      }
      return WriteAnimation(*outcome.decoded, path);
    }
    case DecodedExportFormat::kObjFrames:
      return WriteFrames(*outcome.decoded, path, FrameFormat::kObj);
    case DecodedExportFormat::kPlyFrames:
      return WriteFrames(*outcome.decoded, path, FrameFormat::kPly);
    case DecodedExportFormat::kGlb:
    case DecodedExportFormat::kGltf: {
      GltfWriteOptions options;
      options.binary = format == DecodedExportFormat::kGlb;
      return WriteGltf(*outcome.decoded, path, options);
    }
    case DecodedExportFormat::kFamcStream:
      break;
  }
  return InternalError("unknown export format");
}

}  // namespace famc::widgets
