#include "gl_program.h"

namespace famc::player {
namespace {

std::string InfoLog(GLuint object, bool is_program) {
  GLint length = 0;
  if (is_program)
    glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  else
    glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<size_t>(length > 0 ? length : 1), '\0');
  if (is_program)
    glGetProgramInfoLog(object, length, nullptr, log.data());
  else
    glGetShaderInfoLog(object, length, nullptr, log.data());
  return log.c_str();
}

StatusOr<GLuint> CompileShader(GLenum type, const std::string& source, const char* what) {
  const GLuint shader = glCreateShader(type);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = InfoLog(shader, false);
    glDeleteShader(shader);
    return InternalError(std::string(what) + " shader does not compile: " + log);
  }
  return shader;
}

}  // namespace

std::string SpliceAfterVersion(std::string_view main_source, std::string_view library) {
  const size_t end_of_line = main_source.find('\n');
  if (end_of_line == std::string_view::npos) return std::string(main_source);
  std::string out(main_source.substr(0, end_of_line + 1));
  out += library;
  out += '\n';
  out += main_source.substr(end_of_line + 1);
  return out;
}

StatusOr<GLuint> LinkProgram(const std::string& vertex_source, const std::string& fragment_source,
                             const std::vector<const char*>& feedback_varyings) {
  FAMC_ASSIGN_OR_RETURN(const GLuint vs, CompileShader(GL_VERTEX_SHADER, vertex_source, "vertex"));
  auto fs = CompileShader(GL_FRAGMENT_SHADER, fragment_source, "fragment");
  if (!fs.ok()) {
    glDeleteShader(vs);
    return fs.status();
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, *fs);
  if (!feedback_varyings.empty())
    glTransformFeedbackVaryings(program, static_cast<GLsizei>(feedback_varyings.size()),
                                feedback_varyings.data(), GL_INTERLEAVED_ATTRIBS);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(*fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = InfoLog(program, true);
    glDeleteProgram(program);
    return InternalError("shader program does not link: " + log);
  }
  return program;
}

}  // namespace famc::player
