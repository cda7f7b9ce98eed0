#pragma once
// The fuzzers' one helper: the readers under test take file names, so each input is written to a
// file of its own per process (in /dev/shm where there is one: no disk traffic at a million
// inputs).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace clever::fuzz {

/// Writes `data` to this process's input file with the extension `ext` (".yaml", ".csv") and
/// returns its path.
inline std::string WriteInput(const std::uint8_t* data, std::size_t size, const std::string& ext) {
  static const std::filesystem::path dir =
      std::filesystem::exists("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path();
  const std::string path = (dir / ("clever_fuzz_" + std::to_string(::getpid()) + ext)).string();
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace clever::fuzz
