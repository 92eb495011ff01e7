#pragma once
/// A trial read of an HDF5 file that tailsim did not seal (hdf5_seal.h), run in a child
/// process. The HDF5 library trusts the structure it parses: a damaged or hostile file can
/// crash it (SIGSEGV in its heap readers), hang it or make it allocate without limit, and
/// nothing inside the process can recover from that. So before such a file is opened for
/// real, a forked child reads every group, dataset and attribute in it; the file is only
/// opened here if the child finished cleanly within kProbeSeconds. The same reads in this
/// process then meet a structure the library has already walked without failing. A group
/// or attribute list the child cannot read refuses the file: objects below it would reach
/// this process untried (a fuzzer found exactly that crash in H5HG_read). The child's
/// standard error goes to /dev/null: a crash inside the library is reported by this
/// process's one-line InputError, not by the library's (or a sanitizer's) dying words.

#include <filesystem>

namespace tailsim::hdf5 {

/// Wall-clock limit of the trial read (a sane tailsim file of any size reads in well
/// under a second; this only catches files that make the library loop). Kept short: a
/// caller that retries the read (libFuzzer re-runs an input to confirm a leak) pays it twice.
inline constexpr unsigned kProbeSeconds = 10;

/// Returns if a child process read every object of `path` without crashing, hanging or
/// exceeding the size limits; otherwise an InputError naming the file and what happened.
void probe_in_child(const std::filesystem::path& path);

}  // namespace tailsim::hdf5
