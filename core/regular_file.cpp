#include "core/regular_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>

#include "core/input_error.h"

namespace tailsim {
namespace {

InputError file_error(const std::filesystem::path& file, std::string problem, std::string fix) {
  InputLocation where;
  where.file = file.string();
  return InputError(std::move(where), std::move(problem), std::move(fix));
}

// What a stat mode is, for a file that is not a regular one.
const char* type_name(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "of another type";
}

}  // namespace

RegularFile::RegularFile(const std::filesystem::path& path, std::string_view role, std::string fix)
    : path_(path), role_(role), fix_(std::move(fix)) {
  // O_NONBLOCK: opening a FIFO without a writer returns at once instead of waiting.
  fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) {
    const int err = errno;
    if (err == ENOENT) throw file_error(path, role_ + " does not exist", fix_);
    throw file_error(
        path, std::string("cannot open ").append(role_).append(": ").append(std::strerror(err)),
        fix_);
  }
  struct stat st {};
  const bool stat_ok = ::fstat(fd_, &st) == 0;
  if (!stat_ok || !S_ISREG(st.st_mode)) {
    const std::string what = stat_ok ? type_name(st.st_mode) : "of unknown type";
    ::close(fd_);
    fd_ = -1;
    throw file_error(
        path, role_ + " is " + what + ", not a regular file (only regular files are read)", fix_);
  }
  size_ = static_cast<std::uintmax_t>(st.st_size);
  // A regular file never blocks; reads below are plain blocking reads.
  ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) & ~O_NONBLOCK);
}

RegularFile::~RegularFile() {
  if (fd_ >= 0) ::close(fd_);
}

RegularFile::Prefix RegularFile::read_prefix(
    std::uintmax_t max_bytes,
    const std::function<void(const unsigned char*, std::size_t)>& sink) const {
  std::vector<unsigned char> block(std::size_t{1} << 20);
  Prefix p;
  for (;;) {
    // One byte beyond the bound tells whether the file is longer; it is not fed.
    const std::uintmax_t left = max_bytes - p.bytes;  // written so that no bound overflows
    const std::uintmax_t want = left >= block.size() ? block.size() : left + 1;
    const ssize_t n =
        ::pread(fd_, block.data(), static_cast<std::size_t>(want), static_cast<off_t>(p.bytes));
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      throw file_error(path_, "cannot read " + role_ + ": " + std::strerror(err), fix_);
    }
    if (n == 0) return p;
    auto got = static_cast<std::uintmax_t>(n);
    if (p.bytes + got > max_bytes) {
      got = max_bytes - p.bytes;
      p.longer = true;
    }
    sink(block.data(), static_cast<std::size_t>(got));
    p.bytes += got;
    if (p.longer) return p;
  }
}

std::string RegularFile::read_all(std::uintmax_t max_bytes) const {
  std::string text;
  const Prefix p = read_prefix(max_bytes, [&text](const unsigned char* data, std::size_t n) {
    text.append(reinterpret_cast<const char*>(data), n);
  });
  if (p.longer)
    throw file_error(path_, role_ + " is larger than " + std::to_string(max_bytes) + " bytes",
                     fix_);
  return text;
}

}  // namespace tailsim
