// famc/widgets/decoded_export.h: writing the inspector's current encode result to disk.
//
// The decoded animation goes through the codec's writers (famc/io.h), the stream is the .famc
// bytes the decoder read. Every file is written to a temporary name and renamed, so an existing
// file is never left half-written. Thread-safe (pure functions of their arguments); the window
// runs them on a worker thread.
#pragma once

#include <filesystem>
#include <string>

#include "famc/status.h"

namespace famc {
struct Animation;
}

namespace famc::widgets {

struct EncodeOutcome;

enum class DecodedExportFormat {
  kFamcStream,  // the .famc bytes
  kPc2,         // X.pc2 point cache plus X.obj connectivity beside it
  kObjFrames,   // a folder of OBJ files, one per frame
  kPlyFrames,   // a folder of PLY files, one per frame
  kGlb,         // glTF binary: the key frame plus one morph target per frame (famc::WriteGltf)
  kGltf,        // the same as glTF JSON with the buffer embedded
};

// The format a user's path asks for: .famc, .pc2, .glb, .gltf, otherwise a folder (OBJ unless
// `ply_frames`).
DecodedExportFormat DecodedExportFormatForPath(const std::filesystem::path& path, bool ply_frames);

// Writes `outcome` in `format` to `path`. `input` is the path of the original animation (may be
// empty): writing onto it, or into it when it is a folder of frames, is refused with
// InvalidArgument, so an export never destroys the user's data. InvalidArgument also when the
// outcome has no decoded animation or no stream.
Status ExportDecoded(const EncodeOutcome& outcome, DecodedExportFormat format,
                     const std::filesystem::path& path, const std::filesystem::path& input = {});

}  // namespace famc::widgets
