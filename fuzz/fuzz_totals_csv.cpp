// Fuzz target: the estimated-totals CSV reader (database_builder/estimated_totals_csv.h),
// the builder's flight-test input (tailsim build, a campaign's `totals`).
#include "database_builder/estimated_totals_csv.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = tailsim::fuzz::scratch_file(data, size, "totals.csv");
  return tailsim::fuzz::expect_reported(
      [&] { tailsim::database_builder::read_estimated_totals_csv(path); });
}
