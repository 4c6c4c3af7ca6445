#pragma once
// A GLSL program compiled from a vertex and a fragment shader file.
#include <filesystem>
#include <string>
#include <unordered_map>

#include "gl.h"

namespace clothsim {

class ShaderProgram {
 public:
  // Reads, compiles and links NAME.vert and NAME.frag from `dir`. Throws
  // clothsim::Error naming the file and quoting the driver's log on failure.
  ShaderProgram(const std::filesystem::path& dir, const std::string& name);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const { glUseProgram(program_); }
  // Setters for the program in use; names the shader does not declare are ignored.
  void set(const char* name, const float* mat4_column_major);
  void set_vec3(const char* name, float x, float y, float z);
  void set_float(const char* name, float v);
  void set_int(const char* name, int v);  // ints, bools and sampler units
  GLuint id() const { return program_; }

 private:
  GLint location(const char* name);
  GLuint program_ = 0;
  std::unordered_map<std::string, GLint> locations_;
};

}  // namespace clothsim
