#pragma once
/// A file opened for reading only if it is a regular file (after following symlinks), and
/// read only up to a stated bound. A registry's index, its published files and a candidate
/// may have been replaced, by accident or on purpose, with a FIFO (open would block), a
/// device such as /dev/zero (reading never ends), a directory or a socket. The file is
/// opened with O_NONBLOCK and its type is checked on the open descriptor (fstat), so the
/// check and the read are about the same file.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace tailsim {

class RegularFile {
 public:
  /// Opens `path`; `role` names it in messages ("the registry index"), `fix` says what to
  /// do when it is not a readable regular file. Throws InputError naming the file if it
  /// does not exist, cannot be opened, or is not a regular file (saying what it is).
  RegularFile(const std::filesystem::path& path, std::string_view role, std::string fix);
  ~RegularFile();
  RegularFile(const RegularFile&) = delete;
  RegularFile& operator=(const RegularFile&) = delete;

  const std::filesystem::path& path() const noexcept { return path_; }
  std::uintmax_t size() const noexcept { return size_; }  ///< bytes when it was opened

  /// Feeds the first `max_bytes` bytes, block by block, to `sink`; returns how many bytes
  /// were fed and whether the file holds more than `max_bytes`. InputError on a read error.
  struct Prefix {
    std::uintmax_t bytes = 0;
    bool longer = false;
  };
  Prefix read_prefix(std::uintmax_t max_bytes,
                     const std::function<void(const unsigned char*, std::size_t)>& sink) const;

  /// The whole content. InputError naming the file if it holds more than `max_bytes`.
  std::string read_all(std::uintmax_t max_bytes) const;

 private:
  std::filesystem::path path_;
  std::string role_;
  std::string fix_;
  std::uintmax_t size_ = 0;
  int fd_ = -1;
};

}  // namespace tailsim
