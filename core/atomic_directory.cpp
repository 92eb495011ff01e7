#include "core/atomic_directory.h"

#include <fcntl.h>
#include <stdlib.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

#include "core/input_error.h"

namespace tailsim {
namespace {

namespace fs = std::filesystem;

InputError error(const fs::path& file, std::string problem, std::string fix) {
  InputLocation where;
  where.file = file.string();
  return InputError(std::move(where), std::move(problem), std::move(fix));
}

[[noreturn]] void fail(const fs::path& target, const std::string& what, int err) {
  throw error(target, what + ": " + std::strerror(err), "check the output folder and the disk");
}

void fsync_path(const fs::path& path, int flags, const fs::path& target) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
  if (fd < 0) fail(target, "cannot open " + path.string() + " to sync it", errno);
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) fail(target, "cannot sync " + path.string(), err);
}

InputError refuse_existing(const fs::path& target) {
  return error(target, "the output folder already exists and is not empty",
               "choose a new folder, or remove the existing one deliberately");
}

}  // namespace

void write_directory_atomically(const fs::path& target_path,
                                const std::function<void(const fs::path& temp)>& write) {
  // "out/" names the folder out.
  const fs::path target = target_path.has_filename() ? target_path : target_path.parent_path();
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(target, ec);
  if (st.type() == fs::file_type::directory) {
    if (!fs::is_empty(target, ec)) throw refuse_existing(target);
  } else if (st.type() != fs::file_type::not_found) {
    throw error(target, "something that is not a folder is already there",
                "choose a new folder name");
  }
  if (!fs::is_directory(parent, ec))
    throw error(target, "the folder " + parent.string() + " it would be made in does not exist",
                "create the parent folder first, or choose another output folder");
  // Appended piecewise: g++ 12 -O2 gives a false -Wrestrict on "." + std::string.
  std::string name = ".";
  name += target.filename().string();
  name += ".tmp." + std::to_string(::getpid()) + ".XXXXXX";
  std::string pattern = (parent / name).string();
  if (::mkdtemp(pattern.data()) == nullptr)
    fail(target, "cannot create a temporary folder in " + parent.string(), errno);
  const fs::path temp = pattern;
  try {
    write(temp);
    for (const auto& entry : fs::directory_iterator(temp))
      fsync_path(entry.path(), O_RDONLY, target);
    fsync_path(temp, O_RDONLY | O_DIRECTORY, target);
    if (::rename(temp.c_str(), target.c_str()) != 0) {
      const int err = errno;
      if (err == ENOTEMPTY || err == EEXIST) throw refuse_existing(target);
      if (err == ENOTDIR)
        throw error(target, "something that is not a folder is already there",
                    "choose a new folder name");
      fail(target, "cannot move the finished folder into place", err);
    }
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(temp, ignored);
    throw;
  }
  fsync_path(parent, O_RDONLY | O_DIRECTORY, target);
}

}  // namespace tailsim
