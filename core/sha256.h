#pragma once
/// SHA-256 (FIPS 180-4) of bytes and of files, as 64 lower-case hex digits: the fingerprint
/// of every input of a database build, of every published database file and the seal of
/// every HDF5 file tailsim writes (hdf5_seal.h). Computed by
/// OpenSSL's EVP interface; files are read in 1 MiB blocks, so any size is fine.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "core/regular_file.h"

namespace tailsim {

/// Hex SHA-256 of `bytes`.
std::string sha256_hex(std::span<const unsigned char> bytes);
std::string sha256_hex(std::string_view text);

/// Hex SHA-256 of the file from byte `skip` on (the whole file by default). InputError
/// naming the file if it cannot be read.
std::string sha256_file(const std::filesystem::path& path, std::uint64_t skip = 0);

/// Hex SHA-256 of a regular file's first `max_bytes` bytes, how many there were, and
/// whether the file holds more (then the hash is not the whole file's). Reading stops at
/// the bound, so a file that grows while it is read cannot keep it busy. Registries hash
/// their files this way, bounded by the size the index states.
struct BoundedDigest {
  std::string sha256;
  std::uintmax_t bytes = 0;
  bool longer = false;
};
BoundedDigest sha256_regular_file(const RegularFile& file, std::uintmax_t max_bytes);

/// True if `text` is 64 lower-case hex digits (the form the functions above return).
bool is_sha256_hex(std::string_view text);

}  // namespace tailsim
