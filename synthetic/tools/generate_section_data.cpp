// tailsim_generate_section_data: writes a SYNTHETIC tailplane section data set
// (synthetic/section_data.h) as CSV or HDF5, chosen by the extension: the OSU-like Twin
// Otter's (the default) or the SYNTHETIC trainer's.
//   tailsim_generate_section_data [--aircraft twin-otter|trainer] [--seed N] [--no-noise]
//                                 OUTPUT.csv|OUTPUT.h5
// The shipped data/windtunnel/osu_twin_otter_synthetic.csv is this with the defaults,
// data/windtunnel/trainer_tail_synthetic.csv with --aircraft trainer.

#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include "core/input_error.h"
#include "synthetic/section_data.h"
#include "synthetic/tools/tool_command_line.h"
#include "windtunnel_data/section_csv.h"
#include "windtunnel_data/section_hdf5.h"

int main(int argc, char** argv) {
  using namespace tailsim::windtunnel_data;
  using namespace tailsim::synthetic;
  SyntheticOptions options;
  std::string aircraft = "twin-otter";
  std::filesystem::path output;
  CLI::App app{
      "Writes a SYNTHETIC tailplane section data set (docs/windtunnel-data.md) as CSV or HDF5, "
      "chosen by the extension. The shipped data/windtunnel/osu_twin_otter_synthetic.csv is "
      "this with the defaults, data/windtunnel/trainer_tail_synthetic.csv with --aircraft "
      "trainer.",
      "tailsim_generate_section_data"};
  app.add_option("--aircraft", aircraft,
                 "twin-otter: the OSU-like Twin Otter tailplane; trainer: the SYNTHETIC "
                 "trainer's (not a real aircraft)")
      ->check(CLI::IsMember({"twin-otter", "trainer"}))
      ->capture_default_str();
  app.add_option("--seed", options.seed, "Random seed of the measurement scatter")
      ->capture_default_str();
  app.add_flag_callback(
      "--no-noise", [&] { options.noise = false; }, "No measurement scatter");
  app.add_option("OUTPUT", output, "OUTPUT.csv, OUTPUT.h5 or OUTPUT.hdf5")->required();
  if (const auto stop = tailsim::synthetic::parse_command_line(app, argc, argv)) return *stop;
  try {
    const SectionDataSet data =
        aircraft == "trainer" ? synthetic_trainer_tail(options) : synthetic_osu_twin_otter(options);
    const std::string ext = output.extension().string();
    if (ext == ".csv") {
      write_section_csv(output, data);
    } else if (ext == ".h5" || ext == ".hdf5") {
      write_section_hdf5(output, data);
    } else {
      std::fprintf(stderr, "error: OUTPUT must end in .csv, .h5 or .hdf5\n");
      return 2;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
