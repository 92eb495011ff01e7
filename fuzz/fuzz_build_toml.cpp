// Fuzz target: the build campaign TOML reader (workflows/build_campaign.h). Files it names
// resolve beside the scratch file, where there are none.
#include "fuzz_input.h"
#include "workflows/build_campaign.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = tailsim::fuzz::scratch_file(data, size, "campaign.toml");
  return tailsim::fuzz::expect_reported([&] { tailsim::workflows::read_campaign(path); });
}
