// Fuzz target: the SIDPAC .mat reader (flight_data/sidpac_mat_reader.h).
#include "flight_data/read_maneuver.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = tailsim::fuzz::scratch_file(data, size, "record.mat");
  return tailsim::fuzz::expect_reported([&] { tailsim::flight_data::read_maneuvers(path); });
}
