// Fuzz target: the campaign HDF5 reader (flight_data/campaign_hdf5.h), through the seal
// check and the trial read of unsealed files (core/hdf5_seal.h, core/hdf5_probe.h).
#include "flight_data/read_maneuver.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = tailsim::fuzz::scratch_file(data, size, "campaign.h5");
  return tailsim::fuzz::expect_reported([&] { tailsim::flight_data::read_maneuvers(path); });
}
