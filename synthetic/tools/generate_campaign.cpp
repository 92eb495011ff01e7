// tailsim_generate_campaign: writes a SYNTHETIC flight-test campaign
// (synthetic/campaign_generator.h, docs/campaign.md): one CSV per maneuver and campaign.toml.
//   tailsim_generate_campaign [--aircraft twin-otter|trainer] [--seed N] [--no-noise]
//                             [--no-biases] [--no-turbulence] [--threads N] OUTPUT_DIR
// The shipped data/campaign/ is this with the defaults, data/campaigns/trainer/ with
// --aircraft trainer.

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include "synthetic/campaign_generator.h"
#include "synthetic/tools/tool_command_line.h"

int main(int argc, char** argv) {
  tailsim::synthetic::CampaignOptions options;
  unsigned threads = 0;
  std::string aircraft = "twin-otter";
  std::string output;
  CLI::App app{
      "Writes a SYNTHETIC flight-test campaign: one CSV per maneuver and campaign.toml "
      "(docs/campaign.md). The shipped data/campaign/ is this with the defaults, "
      "data/campaigns/trainer/ with --aircraft trainer.",
      "tailsim_generate_campaign"};
  app.add_option("--aircraft", aircraft,
                 "twin-otter: the reference Twin Otter's campaign; trainer: the SYNTHETIC "
                 "trainer's (not a real aircraft)")
      ->check(CLI::IsMember({"twin-otter", "trainer"}))
      ->capture_default_str();
  app.add_option("--seed", options.seed, "Random seed of noise, biases and turbulence")
      ->capture_default_str();
  app.add_option("--threads", threads, "Worker threads (0: all cores); output is identical")
      ->capture_default_str();
  app.add_flag_callback(
      "--no-noise", [&] { options.noise = false; }, "No sensor noise");
  app.add_flag_callback(
      "--no-biases", [&] { options.biases = false; }, "No sensor biases or scale factors");
  app.add_flag_callback(
      "--no-turbulence", [&] { options.turbulence = false; }, "No turbulence");
  app.add_option("OUTPUT_DIR", output, "Folder to write (created)")->required();
  if (const auto stop = tailsim::synthetic::parse_command_line(app, argc, argv)) return *stop;
  try {
    const auto start = std::chrono::steady_clock::now();
    const auto campaign = aircraft == "trainer" ? tailsim::synthetic::trainer_campaign()
                                                : tailsim::synthetic::twin_otter_campaign();
    const auto summary = tailsim::synthetic::generate_campaign(campaign, output, options, threads);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%zu maneuvers, %zu bytes, %.2f s -> %s\n", summary.files.size(), summary.bytes,
                seconds, output.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
