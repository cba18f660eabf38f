// Compiling and linking the player's GLSL programs.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "famc/status.h"
#include "gl_api.h"

namespace famc::player {

// `main_source` with `library` inserted after its first line (the #version line): GLSL 3.30 has
// no #include, so shared code (colormaps.glsl) is spliced in.
std::string SpliceAfterVersion(std::string_view main_source, std::string_view library);

// Compiles and links a vertex + fragment program; `feedback_varyings` (may be empty) are captured
// interleaved by transform feedback. Errors carry the shader's info log. Needs a current context.
StatusOr<GLuint> LinkProgram(const std::string& vertex_source, const std::string& fragment_source,
                             const std::vector<const char*>& feedback_varyings);

}  // namespace famc::player
