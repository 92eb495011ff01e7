#pragma once
/// An advisory lock (flock(2)) on a registry's lock file, held for the object's lifetime:
/// exclusive for whoever changes the index or removes temporaries (db gc), shared for a
/// publisher between creating its temporary file and renaming it into place, so that gc
/// never removes a temporary a live publisher is writing. Each RegistryLock opens the file
/// itself, and flock locks belong to the open file description, so two threads of one
/// process exclude each other too. The kernel drops the lock when the holder dies, so a
/// killed publisher never leaves the registry locked.

#include <filesystem>

namespace tailsim::database_builder {

enum class LockMode { shared, exclusive };

class RegistryLock {
 public:
  /// Creates `lock_file` (an empty regular file) if needed and blocks until the lock is
  /// held. InputError naming the file if it cannot be created, opened or locked, or if
  /// something else than a regular file (a directory, a symbolic link, a FIFO) is there.
  explicit RegistryLock(const std::filesystem::path& lock_file,
                        LockMode mode = LockMode::exclusive);
  ~RegistryLock();
  RegistryLock(const RegistryLock&) = delete;
  RegistryLock& operator=(const RegistryLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace tailsim::database_builder
