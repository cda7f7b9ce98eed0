#include "clever/core/data_root.h"

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <system_error>

namespace clever {
namespace fs = std::filesystem;

fs::path DataRoot() {
  const char* env = std::getenv("CLEVER_DATA_DIR");
  if (env != nullptr && *env != '\0') {
    fs::path dir(env);
    if (!fs::is_directory(dir / "models")) {
      throw std::runtime_error(
          "CLEVER_DATA_DIR is '" + dir.string() +
          "', which holds no models/ directory (it should be PREFIX/share/clever)");
    }
    return dir;
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot read /proc/self/exe: " + ec.message());
  // PREFIX/bin/clever -> PREFIX/share/clever; BUILD/tools/clever -> BUILD/share/clever.
  fs::path dir = exe.parent_path().parent_path() / "share" / "clever";
  if (!fs::is_directory(dir / "models")) {
    throw std::runtime_error(
        "cannot find clever's data: " + (dir / "models").string() + " (from " + exe.string() +
        ") is not a directory; reinstall, or set CLEVER_DATA_DIR to PREFIX/share/clever");
  }
  return dir;
}

}  // namespace clever
