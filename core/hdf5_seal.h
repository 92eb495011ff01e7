#pragma once
/// The seal of a tailsim HDF5 file: the first 512 bytes of every HDF5 file tailsim writes
/// are an HDF5 user block (which HDF5, h5py and h5dump skip) holding the SHA-256 of the
/// rest of the file. A sealed file whose bytes changed after tailsim wrote it (truncated,
/// corrupted, edited in place) is refused before the HDF5 library parses a byte of it, so
/// damage is a clear error instead of garbage values or a crash inside HDF5.
///
/// User block layout (ASCII, NUL-padded to 512 bytes):
///   "tailsim-hdf5-seal 1\nsha256 <64 hex digits>\n"

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace tailsim::hdf5 {

inline constexpr std::size_t kSealBlockSize = 512;

/// The bytes of the file: the seal block, then the HDF5 image (as H5Fget_file_image gives
/// it, without its user block; HDF5 finds the superblock at offset 512 by its signature).
std::string sealed_file(std::string_view image);

/// The HDF5 image inside the bytes of a file: after the seal block if sealed, else all of
/// it if it starts with the HDF5 signature; empty if neither.
std::string_view hdf5_image(std::string_view file);

enum class Seal { absent, intact };

/// absent: the file carries no tailsim seal (written by another program or an older
/// tailsim). intact: the seal matches the content. A seal that does not match, or a file
/// that cannot be read, is an InputError naming the file.
Seal check_seal(const std::filesystem::path& path);

}  // namespace tailsim::hdf5
