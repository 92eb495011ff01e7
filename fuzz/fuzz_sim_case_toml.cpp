// Fuzz target: the simulation case TOML reader (workflows/sim_case.h).
#include "fuzz_input.h"
#include "workflows/sim_case.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = tailsim::fuzz::scratch_file(data, size, "case.toml");
  return tailsim::fuzz::expect_reported(
      [&] { tailsim::workflows::read_sim_case(path.string()); });
}
