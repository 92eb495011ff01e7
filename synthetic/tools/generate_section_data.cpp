// tailsim_generate_section_data: writes the SYNTHETIC OSU Twin Otter tailplane section data
// set (synthetic/section_data.h) as CSV or HDF5, chosen by the extension.
//   tailsim_generate_section_data [--seed N] [--no-noise] OUTPUT.csv|OUTPUT.h5
// The shipped data/windtunnel/osu_twin_otter_synthetic.csv is this with the defaults.

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <string_view>

#include "core/input_error.h"
#include "synthetic/section_data.h"
#include "windtunnel_data/section_csv.h"
#include "windtunnel_data/section_hdf5.h"

namespace {

constexpr const char* kUsage =
    "usage: tailsim_generate_section_data [--seed N] [--no-noise] OUTPUT.csv|OUTPUT.h5\n";

int usage_error(const std::string& problem) {
  std::fprintf(stderr, "error: %s\n%s", problem.c_str(), kUsage);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace tailsim::windtunnel_data;
  using namespace tailsim::synthetic;
  SyntheticOptions options;
  std::filesystem::path output;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--seed" && i + 1 < argc) {
      const std::string_view text = argv[++i];
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), options.seed);
      if (ec != std::errc() || end != text.data() + text.size()) {
        return usage_error(std::string("--seed needs a non-negative integer, got ").append(text));
      }
    } else if (arg == "--no-noise") {
      options.noise = false;
    } else if (output.empty() && !arg.starts_with("-")) {
      output = arg;
    } else {
      return usage_error(std::string("unexpected argument ").append(arg));
    }
  }
  if (output.empty()) return usage_error("no OUTPUT file");
  try {
    const SectionDataSet data = synthetic_osu_twin_otter(options);
    const std::string ext = output.extension().string();
    if (ext == ".csv") {
      write_section_csv(output, data);
    } else if (ext == ".h5" || ext == ".hdf5") {
      write_section_hdf5(output, data);
    } else {
      return usage_error("OUTPUT must end in .csv, .h5 or .hdf5");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
