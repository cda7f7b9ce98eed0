#include "clever/core/file_io.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "clever/core/error.h"

namespace clever {

std::string ReadFileBounded(const std::string& path, std::size_t max_bytes) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) throw InputError(path + ": no such file");
  if (!std::filesystem::is_regular_file(status)) throw InputError(path + ": not a regular file");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(path + ": cannot read its size");
  if (size > max_bytes) {
    throw InputError(path + ": " + std::to_string(size) + " bytes, more than the limit of " +
                     std::to_string(max_bytes));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open for reading");
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::size_t>(in.gcount()) != size) throw InputError(path + ": short read");
  return bytes;
}

std::string RegularFileProblem(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (status.type() == std::filesystem::file_type::not_found) return "does not exist";
  if (ec) return "cannot be accessed: " + ec.message();
  if (!std::filesystem::is_regular_file(status)) return "is not a regular file";
  return "";
}

void WriteFileAtomically(const std::string& path, const std::string& bytes) {
  WriteTemporary(path, bytes);
  CommitTemporary(path);
}

void WriteTemporary(const std::string& path, const std::string& bytes) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw RunError(tmp + ": cannot open for writing");
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) {
      out.close();
      std::remove(tmp.c_str());
      throw RunError(tmp + ": write failed (disk full?)");
    }
  }
}

void CommitTemporary(const std::string& path) {
  const std::string tmp = path + ".tmp";
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw RunError(path + ": cannot rename " + tmp + " onto it: " + ec.message());
  }
}

std::string OutputNameProblem(const std::string& name) {
  if (name.empty()) return "an empty name";
  if (name == "." || name == "..") return "'" + name + "' is not a name of its own";
  if (name.size() > 128) return std::to_string(name.size()) + " bytes, more than 128";
  for (const char c : name) {
    if (c == '/' || c == '\\')
      return "'" + name + "' holds a path separator: outputs would land outside runs/";
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      return "it holds a control character (a newline or tab)";
  }
  return "";
}

}  // namespace clever
