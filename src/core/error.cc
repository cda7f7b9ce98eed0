#include "clever/core/error.h"

namespace clever {

std::string FormatLocation(const std::string& file, int line, const std::string& key,
                           const std::string& message) {
  std::string out;
  if (!file.empty()) {
    out += file;
    if (line > 0) out += ":" + std::to_string(line);
    out += ": ";
  }
  if (!key.empty()) out += "key '" + key + "': ";
  out += message;
  return out;
}

InputError::InputError(const std::string& file, int line, const std::string& key,
                       const std::string& message)
    : std::runtime_error(FormatLocation(file, line, key, message)),
      file_(file),
      line_(line),
      key_(key) {}

}  // namespace clever
