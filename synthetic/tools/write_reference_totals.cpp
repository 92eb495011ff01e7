// Writes the reference Twin Otter totals (synthetic/reference_twin_otter.h) as the
// estimated-totals CSV the shipped campaign reads: data/campaigns/reference_totals.csv; with
// --aircraft trainer the SYNTHETIC trainer's (synthetic/reference_trainer.h):
// data/campaigns/trainer/reference_totals.csv.
// Usage: tailsim_write_reference_totals [--aircraft twin-otter|trainer] OUT.csv
#include <cstdio>
#include <exception>
#include <string>

#include "database_builder/estimated_totals_csv.h"
#include "synthetic/reference_trainer.h"
#include "synthetic/reference_twin_otter.h"
#include "synthetic/tools/tool_command_line.h"

int main(int argc, char** argv) {
  std::string output;
  std::string aircraft = "twin-otter";
  CLI::App app{
      "Writes the reference Twin Otter totals (SYNTHETIC, the simulator's reference model) as "
      "the estimated-totals CSV the shipped campaign reads (docs/database-build.md); with "
      "--aircraft trainer the SYNTHETIC trainer's.",
      "tailsim_write_reference_totals"};
  app.add_option("--aircraft", aircraft,
                 "twin-otter: the reference Twin Otter's totals; trainer: the SYNTHETIC "
                 "trainer's (not a real aircraft)")
      ->check(CLI::IsMember({"twin-otter", "trainer"}))
      ->capture_default_str();
  app.add_option("OUT", output, "Output CSV")->required();
  if (const auto stop = tailsim::synthetic::parse_command_line(app, argc, argv)) return *stop;
  try {
    tailsim::database_builder::write_estimated_totals_csv(
        output, aircraft == "trainer" ? tailsim::synthetic::reference_trainer_totals()
                                      : tailsim::synthetic::reference_twin_otter_totals());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tailsim_write_reference_totals: %s\n", e.what());
    return 1;
  }
  return 0;
}
