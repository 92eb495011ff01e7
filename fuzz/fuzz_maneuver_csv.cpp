// Fuzz target: the maneuver CSV reader (flight_data/csv_reader.h) with its checks on read.
#include "flight_data/read_maneuver.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = tailsim::fuzz::scratch_file(data, size, "maneuver.csv");
  return tailsim::fuzz::expect_reported([&] { tailsim::flight_data::read_maneuvers(path); });
}
