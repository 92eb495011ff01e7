#include "core/hdf5_seal.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string_view>

#include "core/input_error.h"
#include "core/sha256.h"

namespace tailsim::hdf5 {
namespace {

constexpr std::string_view kMagic = "tailsim-hdf5-seal 1\nsha256 ";
constexpr std::string_view kHdf5Signature = "\x89HDF\r\n\x1a\n";

InputError damaged(const std::filesystem::path& path, const std::string& problem) {
  InputLocation where;
  where.file = path.string();
  return InputError(std::move(where), problem,
                    "the file changed after tailsim wrote it (truncated, corrupted or edited); "
                    "write it again with the tailsim command that made it");
}

}  // namespace

std::string sealed_file(std::string_view image) {
  if (image.compare(0, kHdf5Signature.size(), kHdf5Signature) != 0)
    throw std::logic_error("sealed_file: not an HDF5 image");
  std::string file = std::string(kMagic) + sha256_hex(image) + "\n";
  file.resize(kSealBlockSize, '\0');
  file.append(image);
  return file;
}

std::string_view hdf5_image(std::string_view file) {
  if (file.compare(0, kMagic.size(), kMagic) == 0 && file.size() > kSealBlockSize)
    file.remove_prefix(kSealBlockSize);
  return file.compare(0, kHdf5Signature.size(), kHdf5Signature) == 0 ? file : std::string_view();
}

Seal check_seal(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    InputLocation where;
    where.file = path.string();
    throw InputError(std::move(where), std::string("cannot read the file: ") + std::strerror(errno),
                     "check that the file exists and is readable");
  }
  std::string block(kSealBlockSize, '\0');
  in.read(block.data(), static_cast<std::streamsize>(block.size()));
  block.resize(static_cast<std::size_t>(in.gcount()));
  if (block.compare(0, kMagic.size(), kMagic) != 0) return Seal::absent;
  if (block.size() < kSealBlockSize)
    throw damaged(path, "the file is shorter than its tailsim seal block");
  const std::string stated = block.substr(kMagic.size(), 64);
  if (!is_sha256_hex(stated) || block[kMagic.size() + 64] != '\n')
    throw damaged(path, "the tailsim seal in the file's first 512 bytes is damaged");
  in.close();
  const std::string found = sha256_file(path, kSealBlockSize);
  if (found != stated)
    throw damaged(path, "the content does not match its tailsim seal (SHA-256 " +
                            found.substr(0, 12) + "…, sealed " + stated.substr(0, 12) + "…)");
  return Seal::intact;
}

}  // namespace tailsim::hdf5
