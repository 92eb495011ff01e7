#pragma once
/// Monte Carlo risk of a pushover battery (docs/risk.md): sample i is a realisation of the
/// database (database_realisation.h, inputs drawn from (seed, i)) through which every
/// battery point is flown and assessed (pushover_run.h, pushover_assessment.h). Samples are
/// independent and each depends on (seed, i) only, so any split of the sample range over
/// threads or processes gives the same outcomes; the summary then reads them in sample
/// order, so the figures are bit-identical however the samples were run.
/// Per point: the probability of tail stall, hinge-moment break, stick-force lightening
/// and divergence over the samples the point could be assessed in (a trimmed run that did
/// not leave the tables), each with its Wilson 95 % interval, and the drivers: Spearman
/// rank correlations of each uncertain input with the tail-stall margin
/// (min alpha_t - the stall alpha_t at that elevator, rad: negative = past the stall),
/// largest magnitude first. And per point the tail-stall V-n (vn_diagram.h, level flight,
/// CT free, the point's flap, speed, ice and weight): P(the steady push-over's tail-stall
/// load factor is at or above the pushover's target nz), i.e. the tail stalls before a
/// steady push reaches the target, over the samples whose 1-g trim and scan succeeded.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "core/aero_database.h"
#include "simulator/pushover_assessment.h"
#include "simulator/pushover_run.h"
#include "workflows/binomial_interval.h"
#include "workflows/database_realisation.h"
#include "workflows/uncertainty_model.h"

namespace tailsim::workflows {

struct RiskRequest {
  std::vector<simulator::PushoverRequest> points;  ///< the battery, at the nominal weight
  simulator::PushoverCriteria criteria{};
  UncertaintyModel model = default_uncertainty_model();
  std::uint64_t seed = 0;
};

struct PointOutcome {
  bool assessed = false;  ///< trimmed and inside the tables
  bool tail_stall = false, hinge_break = false, lightening = false, divergent = false;
  double stall_margin = 0.0;   ///< rad
  bool vn_assessed = false;    ///< the V-n scan found the limit or a bound before it
  bool vn_tail_stall = false;  ///< tail-stall nz >= the profile's target nz
};

struct SampleOutcome {
  InputValues inputs{};
  std::vector<PointOutcome> points;  ///< one per request point, in order
};

/// Sample `sample` of the request. Never throws for a realisation the model cannot fly
/// (the point is then not assessed); InputError for a model it cannot realise.
SampleOutcome run_risk_sample(const AeroDatabase& nominal, const RiskRequest& request,
                              std::uint64_t sample);

/// Samples first .. first + count - 1, in order, on `threads` threads (0: all cores).
std::vector<SampleOutcome> run_risk_samples(const AeroDatabase& nominal, const RiskRequest& request,
                                            std::uint64_t first, std::size_t count,
                                            unsigned threads = 0);

/// Outcomes as doubles (for sending between processes) and back: packed_size(points)
/// values per sample, exactly (every value is a double or a 0/1 flag).
std::size_t packed_size(std::size_t points);
void pack(const SampleOutcome& outcome, std::vector<double>& out);
SampleOutcome unpack(std::span<const double> packed, std::size_t points);

struct Probability {
  std::size_t events = 0;
  double p = 0.0;  ///< events / assessed (0 when nothing was assessed)
  ProportionInterval interval;
};

struct Driver {
  UncertainInput input{};
  std::optional<double> rank_correlation;  ///< nothing: undefined (a constant series)
};

struct PointRisk {
  std::size_t assessed = 0, vn_assessed = 0;
  Probability tail_stall, hinge_break, lightening, divergence;
  Probability vn_tail_stall;    ///< over vn_assessed
  std::vector<Driver> drivers;  ///< every input, |correlation| descending, undefined last
};

/// One summary per request point, from the outcomes in sample order.
std::vector<PointRisk> summarise_risk(std::span<const SampleOutcome> outcomes, std::size_t points);

}  // namespace tailsim::workflows
