#pragma once
// Shared by the fuzz targets: tailsim's readers take paths, so each input is written to a
// scratch file (one folder per process, the name's extension choosing the reader), and a
// reader may only answer with InputError or NumericalError. Anything else that escapes —
// another exception, a crash, a sanitizer report, a hang — is a finding.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/input_error.h"
#include "core/numerical_error.h"

namespace tailsim::fuzz {

/// Writes `size` bytes to <temp>/tailsim-fuzz-<pid>/<name> and returns its path.
inline std::filesystem::path scratch_file(const std::uint8_t* data, std::size_t size,
                                          const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("tailsim-fuzz-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

/// Runs `read`; the two error types tailsim reports to users are the expected outcomes.
template <class F>
int expect_reported(F&& read) {
  try {
    read();
  } catch (const InputError&) {
  } catch (const NumericalError&) {
  }
  return 0;
}

}  // namespace tailsim::fuzz
