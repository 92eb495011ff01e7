// Fuzz target: the aerodynamic database reader (core/aero_database.h), which reads
// candidate, published and tuned databases alike.
#include "core/aero_database.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = tailsim::fuzz::scratch_file(data, size, "database.h5");
  return tailsim::fuzz::expect_reported([&] { tailsim::read_aero_database(path); });
}
