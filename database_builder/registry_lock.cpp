#include "database_builder/registry_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "core/input_error.h"

namespace tailsim::database_builder {
namespace {

[[noreturn]] void fail(const std::filesystem::path& lock_file, std::string problem,
                       std::string fix) {
  InputLocation where;
  where.file = lock_file.string();
  throw InputError(std::move(where), std::move(problem), std::move(fix));
}

}  // namespace

RegistryLock::RegistryLock(const std::filesystem::path& lock_file, LockMode mode) {
  const std::string not_regular_fix =
      "remove it: the lock file is an empty regular file that tailsim creates again";
  // Read-only is enough for flock, and lets users who may not write the file share it.
  // O_NOFOLLOW: a symbolic link is refused rather than followed (and created) elsewhere;
  // O_NONBLOCK: a FIFO there does not block the open.
  fd_ = ::open(lock_file.c_str(), O_RDONLY | O_CREAT | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    const int err = errno;
    if (err == ELOOP) fail(lock_file, "the registry lock file is a symbolic link", not_regular_fix);
    if (err == EISDIR) fail(lock_file, "the registry lock file is a directory", not_regular_fix);
    fail(lock_file, std::string("cannot open the registry lock file: ").append(std::strerror(err)),
         "check that the registry folder exists and is writable");
  }
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    fd_ = -1;
    fail(lock_file,
         S_ISDIR(st.st_mode) ? "the registry lock file is a directory"
                             : "the registry lock file is not a regular file",
         not_regular_fix);
  }
  int rc;
  do {
    rc = ::flock(fd_, mode == LockMode::exclusive ? LOCK_EX : LOCK_SH);
  } while (rc != 0 && errno == EINTR);
  if (rc == 0) return;
  const int err = errno;
  ::close(fd_);
  fd_ = -1;
  fail(lock_file, std::string("cannot lock the registry: ").append(std::strerror(err)),
       "use a local file system that supports flock(2) for the registry");
}

RegistryLock::~RegistryLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the last descriptor releases the flock
}

}  // namespace tailsim::database_builder
