#pragma once
// Test support: changes a tailsim HDF5 file in place, as a user editing it would (the
// library writes files whole, so the edit goes through hdf5::updated_image; the file is
// sealed anew, i.e. this is a legitimate rewrite, not tampering).

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>

#include "core/hdf5_file.h"

namespace tailsim::test {

inline void edit_hdf5(const std::filesystem::path& path,
                      const std::function<void(const hdf5::Group& root)>& change) {
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::string edited = hdf5::updated_image(path.string(), bytes, change);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << edited;
}

}  // namespace tailsim::test
