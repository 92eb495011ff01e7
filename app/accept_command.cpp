#include "app/accept_command.h"

#include <fmt/format.h>

#include <cstdio>
#include <memory>
#include <string>

#include "app/exit_code.h"
#include "database_builder/acceptance_record.h"
#include "workflows/candidate_acceptance.h"
#include "workflows/pipeline_campaign.h"

namespace tailsim::cli {
namespace {

struct AcceptArgs {
  std::string campaign;
  std::string candidate;
  unsigned threads = 0;
  bool json = false;
};

int run_accept(const AcceptArgs& a) {
  const workflows::PipelineCampaign campaign = workflows::read_pipeline_campaign(a.campaign);
  workflows::AcceptOptions o;
  o.threads = a.threads;
  o.progress = [](const std::string& line) { std::fprintf(stderr, "accept: %s\n", line.c_str()); };
  const workflows::AcceptResult r = workflows::accept_candidate(campaign, a.candidate, o);
  if (a.json) {
    nlohmann::json j = database_builder::acceptance_json(r.record);
    j["candidate"] = a.candidate;
    std::puts(j.dump(2).c_str());
  } else {
    for (const workflows::ValidationReplay& v : r.acceptance.validation) {
      std::string cells;
      for (const workflows::ChannelValidation& c : v.channels)
        if (c.theil_u_max)
          cells += fmt::format("{}{} {:.3f}{}", cells.empty() ? "" : "  ", c.channel, c.fit.theil_u,
                               c.fit.theil_u <= *c.theil_u_max ? "" : "*");
      fmt::print("  {:<40} {}{}\n", v.plan.id, cells, v.candidate.ok() ? "" : " (replay failed)");
    }
    for (const std::string& f : r.record.failures) fmt::print("FAILED {}\n", f);
    fmt::print("{} {} against {} (sha256 {}); record written into {}\n",
               r.record.passed ? "ACCEPTED:" : "NOT ACCEPTED:",
               r.record.passed ? "every acceptance limit passed" : "limits failed",
               campaign.path.string(), r.record.campaign_sha256, a.candidate);
  }
  return r.record.passed ? kSuccess : kBadInput;
}

}  // namespace

void add_accept_command(CLI::App& app, int& result) {
  auto a = std::make_shared<AcceptArgs>();
  CLI::App* cmd = app.add_subcommand(
      "accept",
      "Judge a candidate database against a pipeline campaign's acceptance limits and record "
      "the verdict in it (db publish requires a passing record)");
  cmd->add_option("CAMPAIGN", a->campaign, "pipeline campaign TOML (its [acceptance] limits)")
      ->required();
  cmd->add_option("CANDIDATE", a->candidate, "candidate database .h5 (changed in place)")
      ->required();
  cmd->add_option("--threads", a->threads, "worker threads (default: all cores)");
  cmd->add_flag("--json", a->json, "write one JSON document to stdout");
  cmd->callback([a, &result] { result = run_accept(*a); });
}

}  // namespace tailsim::cli
