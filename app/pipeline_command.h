#pragma once
/// `tailsim pipeline [CAMPAIGN.toml] [--out DIR] [--registry DIR] [--json]`: the whole job on
/// one campaign (pipeline_run.h), then the report (pipeline_report.h), then publication when
/// every acceptance limit passes: the candidate becomes the next minor version of the
/// registry (1.0.0 when it is empty), unless its tables are bit for bit those of the newest
/// published version, which is then reported instead (a rerun publishes nothing new).
/// Progress on stderr, a summary table (or JSON, ../shared/docs/cli-contract.md) on stdout;
/// exit 1 on failed acceptance, with nothing published.

namespace CLI {
class App;
}

namespace tailsim::cli {

void add_pipeline_command(CLI::App& app, int& result);

}  // namespace tailsim::cli
