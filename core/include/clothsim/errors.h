#pragma once
// Every error a user can cause is one of these typed exceptions; the front end
// prints what() on one line and exits with code 2.
#include <stdexcept>
#include <string>

namespace clothsim {

// Base of all user-caused errors.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A scene file that cannot be read, parsed or validated.
// what() is "FILE: JSON_PATH: MESSAGE" (or "FILE: MESSAGE" when no path applies).
class SceneError : public Error {
 public:
  SceneError(std::string file, std::string json_path, std::string message);
  const std::string& file() const { return file_; }
  const std::string& json_path() const { return json_path_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_, json_path_, message_;
};

// Parameters that make no sense (non-positive time step, negative stiffness...).
class ParamError : public Error {
 public:
  using Error::Error;
};

// Writing an output file or directory failed; earlier files are left intact.
class ExportError : public Error {
 public:
  using Error::Error;
};

}  // namespace clothsim
