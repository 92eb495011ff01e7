#pragma once
/// The processes one command runs on (docs/risk.md "On a cluster"): this process alone, or
/// the ranks of an MPI job when tailsim was started by mpirun (OpenMPI's
/// OMPI_COMM_WORLD_SIZE, or PMI_SIZE of other launchers, in the environment) and built with
/// MPI (CMake found it: TAILSIM_HAVE_MPI). MPI is initialised by the constructor and
/// finalised by the destructor, so only a command that makes a group (tailsim risk) ever
/// touches MPI. Under a launcher with more than one rank, a tailsim built without MPI
/// refuses (InputError) rather than run the whole job once per rank.

#include <cstddef>
#include <vector>

namespace tailsim::cli {

class ProcessGroup {
 public:
  ProcessGroup();
  ~ProcessGroup();
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  int rank() const noexcept { return rank_; }
  int size() const noexcept { return size_; }
  bool distributed() const noexcept { return mpi_; }

  /// On rank 0, every rank's `local` joined in rank order; empty on the other ranks.
  std::vector<double> gather(const std::vector<double>& local) const;

  /// Ends the whole job with `exit_code` (MPI_Abort under MPI; std::exit otherwise): for an
  /// error on one rank while the others may wait in gather().
  [[noreturn]] void abort(int exit_code) const;

 private:
  int rank_ = 0;
  int size_ = 1;
  bool mpi_ = false;
};

/// The half-open share [first, last) of `samples` for `rank` of `size`: contiguous
/// blocks in rank order, so rank-order gathering is sample order.
struct SampleShare {
  std::size_t first = 0, last = 0;
};
SampleShare sample_share(std::size_t samples, int rank, int size);

}  // namespace tailsim::cli
