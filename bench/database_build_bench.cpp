// Full build of the Twin Otter database from its inputs (issue 6 goal: under 5 s).
//   BM_ReferenceBuild: the built-in reference (section data generated in code, 3-D tail,
//     downwash, extension, separation) - what `--db reference` does on every run.
//   BM_CampaignBuild: the shipped campaign from its files (TOML, totals CSV, section CSV),
//     the build, and the atomic HDF5 write of the candidate with provenance hashes.
// Run from the repository root (the campaign path is relative):
//   build/release/bench/tailsim_database_build_bench
#include <benchmark/benchmark.h>

#include <filesystem>

#include "core/aero_database.h"
#include "database_builder/sha256.h"
#include "synthetic/reference_twin_otter.h"
#include "workflows/build_campaign.h"

namespace {

void BM_ReferenceBuild(benchmark::State& state) {
  for (auto _ : state) {
    const tailsim::AeroDatabase db = tailsim::synthetic::reference_twin_otter();
    benchmark::DoNotOptimize(db.wing_body().cx.values().data());
  }
}
BENCHMARK(BM_ReferenceBuild)->Unit(benchmark::kMillisecond);

void BM_CampaignBuild(benchmark::State& state) {
  const auto out = std::filesystem::temp_directory_path() / "tailsim_bench_candidate.h5";
  for (auto _ : state) {
    const auto campaign = tailsim::workflows::read_campaign(tailsim::workflows::kDefaultCampaign);
    const auto built = tailsim::database_builder::build_database(campaign.inputs);
    tailsim::write_aero_database(
        out, built.database, tailsim::Publish::replace,
        {{"input_totals_sha256", tailsim::database_builder::sha256_file(campaign.totals_path)},
         {"input_section_data_sha256",
          tailsim::database_builder::sha256_file(campaign.section_data_path)}});
  }
  std::filesystem::remove(out);
}
BENCHMARK(BM_CampaignBuild)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
