// Fuzz target: the 2-D tailplane section data CSV reader (windtunnel_data/section_csv.h).
#include "fuzz_input.h"
#include "windtunnel_data/section_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = tailsim::fuzz::scratch_file(data, size, "section.csv");
  return tailsim::fuzz::expect_reported([&] { tailsim::windtunnel_data::read_section_csv(path); });
}
