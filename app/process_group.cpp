#include "app/process_group.h"

#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/input_error.h"

#ifdef TAILSIM_HAVE_MPI
#include <mpi.h>
#endif

namespace tailsim::cli {
namespace {

// The job size the launcher announces, 0 when not started by one.
int launcher_size() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* v = std::getenv(name); v != nullptr) return std::atoi(v);
  return 0;
}

}  // namespace

ProcessGroup::ProcessGroup() {
  const int launched = launcher_size();
  if (launched == 0) return;
#ifdef TAILSIM_HAVE_MPI
  int ready = 0;
  MPI_Initialized(&ready);
  if (ready == 0) MPI_Init(nullptr, nullptr);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  mpi_ = true;
#else
  if (launched > 1)
    throw InputError({.channel = "mpirun"},
                     "this tailsim was built without MPI: each of the " + std::to_string(launched) +
                         " ranks would run the whole job",
                     "install libopenmpi-dev and rebuild (CMake finds MPI), or run without mpirun "
                     "(--threads)");
#endif
}

ProcessGroup::~ProcessGroup() {
#ifdef TAILSIM_HAVE_MPI
  if (mpi_) {
    int done = 0;
    MPI_Finalized(&done);
    if (done == 0) MPI_Finalize();
  }
#endif
}

std::vector<double> ProcessGroup::gather(const std::vector<double>& local) const {
  if (!mpi_) return local;
#ifdef TAILSIM_HAVE_MPI
  const int n = static_cast<int>(local.size());
  std::vector<int> counts(rank_ == 0 ? static_cast<std::size_t>(size_) : 0);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<int> offsets(counts.size());
  int total = 0;
  for (std::size_t r = 0; r < counts.size(); ++r) {
    offsets[r] = total;
    total += counts[r];
  }
  std::vector<double> all(static_cast<std::size_t>(total));
  MPI_Gatherv(local.data(), n, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, 0,
              MPI_COMM_WORLD);
  return all;
#else
  return local;
#endif
}

void ProcessGroup::abort(int exit_code) const {
  std::fflush(stdout);
  std::fflush(stderr);
#ifdef TAILSIM_HAVE_MPI
  if (mpi_) MPI_Abort(MPI_COMM_WORLD, exit_code);
#endif
  std::exit(exit_code);
}

SampleShare sample_share(std::size_t samples, int rank, int size) {
  const auto r = static_cast<std::size_t>(rank), k = static_cast<std::size_t>(size);
  return {samples * r / k, samples * (r + 1) / k};
}

}  // namespace tailsim::cli
