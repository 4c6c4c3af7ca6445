#include "shader_program.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <vector>

#include "clothsim/errors.h"

namespace clothsim {
namespace {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read shader " + path.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The driver's log on one line, so the front end's error stays one line.
std::string one_line(std::string log) {
  for (char& c : log)
    if (c == '\n' || c == '\r') c = ' ';
  while (!log.empty() && log.back() == ' ') log.pop_back();
  return log;
}

GLuint compile(GLenum kind, const std::filesystem::path& path) {
  // the files start after the #version line: the GL in use picks it (gl.h)
  const std::string source = glsl_preamble + read_text(path);
  const GLuint shader = glCreateShader(kind);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(std::max(length, 1));
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    glDeleteShader(shader);
    throw Error("shader " + path.string() + " does not compile: " + one_line(log.data()));
  }
  return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const std::filesystem::path& dir, const std::string& name) {
  const GLuint vert = compile(GL_VERTEX_SHADER, dir / (name + ".vert"));
  GLuint frag = 0;
  try {
    frag = compile(GL_FRAGMENT_SHADER, dir / (name + ".frag"));
  } catch (...) {
    glDeleteShader(vert);
    throw;
  }
  program_ = glCreateProgram();
  glAttachShader(program_, vert);
  glAttachShader(program_, frag);
  // every mesh uses the same interleaved layout (mesh_buffers.h)
  glBindAttribLocation(program_, 0, "in_position");
  glBindAttribLocation(program_, 1, "in_normal");
  glBindAttribLocation(program_, 2, "in_uv");  // the cloth's uv buffer (GpuMesh::set_uvs)
  glLinkProgram(program_);
  glDeleteShader(vert);
  glDeleteShader(frag);
  GLint ok = GL_FALSE;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetProgramiv(program_, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(std::max(length, 1));
    glGetProgramInfoLog(program_, length, nullptr, log.data());
    glDeleteProgram(program_);
    throw Error("shaders " + (dir / name).string() + ".vert/.frag do not link: " + one_line(log.data()));
  }
}

ShaderProgram::~ShaderProgram() {
  if (program_) glDeleteProgram(program_);
}

GLint ShaderProgram::location(const char* name) {
  auto it = locations_.find(name);
  if (it == locations_.end()) it = locations_.emplace(name, glGetUniformLocation(program_, name)).first;
  return it->second;
}

void ShaderProgram::set(const char* name, const float* m) { glUniformMatrix4fv(location(name), 1, GL_FALSE, m); }
void ShaderProgram::set_vec3(const char* name, float x, float y, float z) { glUniform3f(location(name), x, y, z); }
void ShaderProgram::set_float(const char* name, float v) { glUniform1f(location(name), v); }
void ShaderProgram::set_int(const char* name, int v) { glUniform1i(location(name), v); }

}  // namespace clothsim
