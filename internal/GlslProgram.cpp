#include <ShapeTF/internal/GlslProgram.h>

namespace shapetf::internal {
namespace {

// The driver's log as it reports it (its length, not a fixed buffer: a long log of a large
// program would otherwise be cut before the line that matters). Shaders and programs have the
// same pair of queries under other names.
template <typename GetInteger, typename GetLog>
std::string infoLog(GLuint object, GetInteger getInteger, GetLog getLog) {
  GLint length = 0;
  getInteger(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(length > 0 ? length : 0), '\0');
  if (length > 0) getLog(object, length, nullptr, &log[0]);
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log.empty() ? "(the driver gave no log)" : log;
}

GLuint compile(const std::string& program, GLenum type, const std::vector<const char*>& sources,
               std::string& error) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, static_cast<GLsizei>(sources.size()), sources.data(), nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    const char* stage = type == GL_VERTEX_SHADER ? "vertex" : "fragment";
    if (!error.empty()) error += '\n';
    error += "GLSL compile error (" + program + ", " + stage + " shader): " + infoLog(shader, glGetShaderiv, glGetShaderInfoLog);
    glDeleteShader(shader);
    return 0;
  }
  return shader;
}

} // namespace

GLuint linkGlslProgram(const std::string& program, const std::vector<const char*>& vertex,
                       const std::vector<const char*>& fragment, std::string& error) {
  // Both stages are compiled even when the first fails, so that one build reports every error.
  const GLuint vs = compile(program, GL_VERTEX_SHADER, vertex, error);
  const GLuint fs = compile(program, GL_FRAGMENT_SHADER, fragment, error);
  if (!vs || !fs) {
    if (vs) glDeleteShader(vs);
    if (fs) glDeleteShader(fs);
    return 0;
  }
  const GLuint linked = glCreateProgram();
  glAttachShader(linked, vs);
  glAttachShader(linked, fs);
  glLinkProgram(linked);
  // Flagged for deletion now, freed with the program: nothing to clean up on either path below.
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(linked, GL_LINK_STATUS, &ok);
  if (!ok) {
    if (!error.empty()) error += '\n';
    error += "GLSL link error (" + program + "): " + infoLog(linked, glGetProgramiv, glGetProgramInfoLog);
    glDeleteProgram(linked);
    return 0;
  }
  return linked;
}

} // namespace shapetf::internal
