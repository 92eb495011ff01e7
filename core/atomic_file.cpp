#include "core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <utility>

#include "core/input_error.h"

namespace tailsim {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const fs::path& file, const std::string& what, int err,
                       const std::string& fix) {
  InputLocation where;
  where.file = file.string();
  throw InputError(std::move(where), what + ": " + std::strerror(err), fix);
}

fs::path directory_of(const fs::path& target) {
  const fs::path dir = target.parent_path();
  return dir.empty() ? fs::path(".") : dir;
}

// Reserves a fresh name beside the target with O_EXCL, so two writers (threads or
// processes) never share a temporary file.
fs::path create_temporary(const fs::path& target) {
  std::random_device entropy;
  // Appended piecewise: g++ 12 -O2 gives a false -Wrestrict on "." + std::string.
  std::string stem = ".";
  stem += target.filename().string();
  stem += ".tmp." + std::to_string(::getpid()) + ".";
  int last_error = 0;
  for (int attempt = 0; attempt < 16; ++attempt) {
    const fs::path temp = directory_of(target) / (stem + std::to_string(entropy()));
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd >= 0) {
      ::close(fd);
      return temp;
    }
    last_error = errno;
    if (last_error != EEXIST) break;
  }
  fail(target, "cannot create a temporary file in " + directory_of(target).string(), last_error,
       "check that the output folder exists and is writable");
}

void fsync_path(const fs::path& path, int flags, const fs::path& target) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    fail(target, "cannot open " + path.string() + " to sync it", err, "");
  }
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) fail(target, "cannot sync " + path.string(), err, "check the disk");
}

void refuse_existing(const fs::path& target) {
  fail(target, "output file already exists", EEXIST,
       "choose a new output path or remove the existing file deliberately");
}

void publish_no_clobber(const fs::path& temp, const fs::path& target) {
  if (::renameat2(AT_FDCWD, temp.c_str(), AT_FDCWD, target.c_str(), RENAME_NOREPLACE) == 0) return;
  int err = errno;
  if (err == EEXIST) refuse_existing(target);
  if (err != EINVAL && err != ENOSYS)
    fail(target, "cannot move the finished file into place", err, "");
  // The file system lacks RENAME_NOREPLACE; link() also refuses an existing name.
  if (::link(temp.c_str(), target.c_str()) != 0) {
    err = errno;
    if (err == EEXIST) refuse_existing(target);
    fail(target, "cannot link the finished file into place", err, "");
  }
  ::unlink(temp.c_str());
}

}  // namespace

void write_file_atomically(const fs::path& target, Publish mode,
                           const std::function<void(const fs::path& temp)>& write) {
  // Fail before the (possibly long) write; publish_no_clobber re-checks atomically.
  if (mode == Publish::no_clobber && fs::exists(target)) refuse_existing(target);
  const fs::path temp = create_temporary(target);
  try {
    write(temp);
    fsync_path(temp, O_RDONLY, target);
    if (mode == Publish::replace) {
      if (::rename(temp.c_str(), target.c_str()) != 0) {
        const int err = errno;
        fail(target, "cannot move the finished file into place", err, "");
      }
    } else {
      publish_no_clobber(temp, target);
    }
  } catch (...) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw;
  }
  fsync_path(directory_of(target), O_RDONLY | O_DIRECTORY, target);
}

}  // namespace tailsim
