#include "core/hdf5_probe.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <optional>
#include <string>

#include "core/hdf5_file.h"
#include "core/input_error.h"

namespace tailsim::hdf5 {
namespace {

// Reads every attribute with each reader until one matches its type; a listing that fails
// propagates (the parent could reach attributes this walk never tried).
void read_attributes(const Object& object) {
  for (const std::string& name : object.attribute_names()) {
    // Whichever reader matches the type succeeds; the others throw InputError.
    try {
      object.read_strings_attribute(name);
      continue;
    } catch (const InputError&) {}
    try {
      object.read_doubles_attribute(name);
      continue;
    } catch (const InputError&) {}
    try {
      object.read_int_attribute(name);
    } catch (const InputError&) {}
  }
}

// Depth-limited: a group that links back to an ancestor is walked kMaxDepth times at most.
void read_group(const Group& group, int depth) {
  constexpr int kMaxDepth = 32;
  read_attributes(group);
  if (depth >= kMaxDepth) return;
  for (const std::string& name : group.children()) {
    if (group.is_group(name)) {
      read_group(group.open_group(name), depth + 1);
    } else if (group.exists(name)) {
      std::optional<Dataset> dataset;
      try {
        dataset.emplace(group.open_dataset(name));
      } catch (const InputError&) {
        continue;  // the parent's open fails the same way, and reaches nothing below it
      }
      read_attributes(*dataset);
      try {
        dataset->dims();
        dataset->read();
      } catch (const InputError&) {}  // not floating point, too large, unreadable values
    }
  }
}

// Child exit statuses.
constexpr int kWalked = 0;        // every object was listed and read (failures reported cleanly)
constexpr int kNotOpened = 5;     // HDF5 refused to open the file: the parent says why
constexpr int kUnlisted = 4;      // a group or attribute list could not be read: objects the
                                  // parent might reach were never tried, so the file is refused
constexpr int kOtherFailure = 3;  // std::bad_alloc or a failure outside InputError

[[noreturn]] void child(const std::filesystem::path& path) {
  std::signal(SIGALRM, SIG_DFL);  // the host's handler (a fuzzer's, say) must not catch it
  // Silent: what a crashing library prints (glibc's abort text, a sanitizer's report) is not
  // for the user; the parent's one-line error says what happened.
  const int null = ::open("/dev/null", O_WRONLY);
  if (null >= 0) ::dup2(null, STDERR_FILENO);
  ::alarm(kProbeSeconds);
  const rlimit no_core{0, 0};
  ::setrlimit(RLIMIT_CORE, &no_core);
  int status = kWalked;
  try {
    std::optional<File> file;
    try {
      file.emplace(File::open_unprobed(path));
    } catch (const InputError&) {
      std::_Exit(kNotOpened);
    }
    read_group(file->root(), 0);
  } catch (const InputError&) {
    status = kUnlisted;
  } catch (...) {
    status = kOtherFailure;
  }
  std::_Exit(status);  // no atexit handlers, no flushing of the parent's stdio buffers
}

InputError refused(const std::filesystem::path& path, const std::string& what) {
  InputLocation where;
  where.file = path.string();
  return InputError(std::move(where), "the HDF5 library " + what + " reading this file",
                    "the file is damaged or not a tailsim HDF5 file; write it again with the "
                    "tool that made it");
}

}  // namespace

void probe_in_child(const std::filesystem::path& path) {
  const pid_t pid = ::fork();
  if (pid < 0)
    throw refused(path,
                  std::string("could not be started (fork: ") + std::strerror(errno) + ") for");
  if (pid == 0) child(path);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw refused(path, "lost its trial process while");
  }
  // Not opened: the parent's own open (which the child survived) reports the reason.
  if (WIFEXITED(status) && (WEXITSTATUS(status) == kWalked || WEXITSTATUS(status) == kNotOpened))
    return;
  if (WIFEXITED(status) && WEXITSTATUS(status) == kUnlisted)
    throw refused(path, "could not list every group and attribute (a damaged structure) when");
  if (WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM)
    throw refused(path, "did not finish within " + std::to_string(kProbeSeconds) + " s");
  if (WIFSIGNALED(status))
    throw refused(path, std::string("crashed (") + ::strsignal(WTERMSIG(status)) + ")");
  throw refused(path, "ran out of memory or failed outside its error reporting");
}

}  // namespace tailsim::hdf5
