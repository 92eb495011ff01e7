#pragma once
/// `tailsim build [CAMPAIGN.toml] [--out CANDIDATE.h5] [--json]`: builds a candidate
/// aerodynamic database from a campaign (docs/database-build.md "Campaign file"): the
/// estimated totals (CSV), the tail section data (CSV), geometry and build options, parsed
/// strictly (an unknown key is an error naming it). The totals may instead be estimated from
/// maneuver files the campaign names (campaign_estimation.h). Writes the database atomically with a
/// /provenance group: SHA-256 of every input file and the campaign as JSON. Without a
/// campaign it uses the shipped data/campaigns/twin_otter.toml (relative to the working
/// directory, i.e. run it from the repository root); without --out it writes candidate.h5.

namespace CLI {
class App;
}

namespace tailsim::cli {

/// Adds the `build` subcommand to `app`; it stores its exit code in `result` when it runs.
void add_build_command(CLI::App& app, int& result);

}  // namespace tailsim::cli
