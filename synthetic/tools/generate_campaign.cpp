// tailsim_generate_campaign: writes the SYNTHETIC reference flight-test campaign
// (synthetic/campaign_generator.h, docs/campaign.md): one CSV per maneuver and campaign.toml.
//   tailsim_generate_campaign [--seed N] [--no-noise] [--no-biases] [--no-turbulence]
//                             [--threads N] OUTPUT_DIR
// The shipped data/campaign/ is this with the defaults.

#include <charconv>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <string_view>

#include "synthetic/campaign_generator.h"

namespace {

constexpr const char* kUsage =
    "usage: tailsim_generate_campaign [--seed N] [--no-noise] [--no-biases] [--no-turbulence]\n"
    "                                 [--threads N] OUTPUT_DIR\n";

int usage_error(const std::string& problem) {
  std::fprintf(stderr, "error: %s\n%s", problem.c_str(), kUsage);
  return 2;
}

template <class Int>
bool parse_int(std::string_view text, Int& value) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size();
}

}  // namespace

int main(int argc, char** argv) {
  tailsim::synthetic::CampaignOptions options;
  unsigned threads = 0;
  std::filesystem::path output;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--seed" && i + 1 < argc) {
      if (!parse_int(argv[++i], options.seed))
        return usage_error(
            std::string("--seed needs a non-negative integer, got ").append(argv[i]));
    } else if (arg == "--threads" && i + 1 < argc) {
      if (!parse_int(argv[++i], threads))
        return usage_error(
            std::string("--threads needs a non-negative integer, got ").append(argv[i]));
    } else if (arg == "--no-noise") {
      options.noise = false;
    } else if (arg == "--no-biases") {
      options.biases = false;
    } else if (arg == "--no-turbulence") {
      options.turbulence = false;
    } else if (output.empty() && !arg.starts_with("-")) {
      output = arg;
    } else {
      return usage_error(std::string("unexpected argument ").append(arg));
    }
  }
  if (output.empty()) return usage_error("no OUTPUT_DIR");
  try {
    const auto start = std::chrono::steady_clock::now();
    const auto summary = tailsim::synthetic::generate_campaign(output, options, threads);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%zu maneuvers, %zu bytes, %.2f s -> %s\n", summary.files.size(), summary.bytes,
                seconds, output.string().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
