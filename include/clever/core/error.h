#pragma once
/// Errors of the loading and configuring regime. Inside the step loop, status values are used
/// instead.
#include <stdexcept>
#include <string>

namespace clever {

/// Bad input (YAML, model, command line): the CLI prints `what()` and exits with code 2.
/// The message names the file, the line (when known), the key and what was expected.
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, int line, const std::string& key, const std::string& message);
  explicit InputError(const std::string& message) : std::runtime_error(message) {}

  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] int line() const { return line_; }  ///< 1-based; 0 when unknown.
  [[nodiscard]] const std::string& key() const { return key_; }

 private:
  std::string file_;
  int line_ = 0;
  std::string key_;
};

/// A run that cannot go on (NaN, MuJoCo warning, energy blow-up, unreachable state): CLI exit
/// code 1.
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Formats "file:line: key: message" leaving out what is unknown.
std::string FormatLocation(const std::string& file, int line, const std::string& key,
                           const std::string& message);

}  // namespace clever
