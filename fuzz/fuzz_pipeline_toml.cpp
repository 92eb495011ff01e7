// Fuzz target: the pipeline campaign TOML reader (workflows/pipeline_campaign.h).
#include "fuzz_input.h"
#include "workflows/pipeline_campaign.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = tailsim::fuzz::scratch_file(data, size, "pipeline.toml");
  return tailsim::fuzz::expect_reported(
      [&] { tailsim::workflows::read_pipeline_campaign(path); });
}
