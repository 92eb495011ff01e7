#pragma once
/// `tailsim accept CAMPAIGN.toml CANDIDATE.h5 [--threads N] [--json]`: judges a candidate
/// (from build, pipeline, tune or by hand) against a pipeline campaign's acceptance limits
/// (the pipeline's validation replays and, when the campaign has a truth, truth recovery:
/// workflows/candidate_acceptance.h) and writes the acceptance record into it (the file is
/// replaced atomically; a candidate inside a registry is refused). Exit 0 accepted, 1
/// failed (the record is written, verdict failed) or bad input. JSON: the record
/// (database_builder::acceptance_json) plus "candidate".

#include <CLI/CLI.hpp>

namespace tailsim::cli {

void add_accept_command(CLI::App& app, int& result);

}  // namespace tailsim::cli
