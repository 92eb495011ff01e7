// Writes the reference Twin Otter totals (synthetic/reference_twin_otter.h) as the
// estimated-totals CSV the shipped campaign reads: data/campaigns/reference_totals.csv.
// Usage: tailsim_write_reference_totals OUT.csv
#include <cstdio>
#include <exception>

#include "database_builder/estimated_totals_csv.h"
#include "synthetic/reference_twin_otter.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: tailsim_write_reference_totals OUT.csv\n");
    return 2;
  }
  try {
    tailsim::database_builder::write_estimated_totals_csv(
        argv[1], tailsim::synthetic::reference_twin_otter_totals());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tailsim_write_reference_totals: %s\n", e.what());
    return 1;
  }
  return 0;
}
