#include "core/hdf5_probe.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <string>

#include "core/hdf5_file.h"
#include "core/input_error.h"

namespace tailsim::hdf5 {
namespace {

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
      try {
        const Dataset dataset = group.open_dataset(name);
        read_attributes(dataset);
        dataset.dims();
        dataset.read();
      } catch (const InputError&) {}
    }
  }
}

[[noreturn]] void child(const std::filesystem::path& path) {
  std::signal(SIGALRM, SIG_DFL);  // the host's handler (a fuzzer's, say) must not catch it
  ::alarm(kProbeSeconds);
  const rlimit no_core{0, 0};
  ::setrlimit(RLIMIT_CORE, &no_core);
  int status = 0;
  try {
    read_group(File::open_unprobed(path).root(), 0);
  } catch (const InputError&) {
    status = 0;  // a reported problem is the parent's to report, in the same words
  } catch (...) {
    status = 3;  // std::bad_alloc or a library failure outside InputError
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
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
  if (WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM)
    throw refused(path, "did not finish within " + std::to_string(kProbeSeconds) + " s");
  if (WIFSIGNALED(status))
    throw refused(path, std::string("crashed (") + ::strsignal(WTERMSIG(status)) + ")");
  throw refused(path, "ran out of memory or failed outside its error reporting");
}

}  // namespace tailsim::hdf5
