#include "workflows/validation_replay.h"

#include <fmt/format.h>

#include <algorithm>

#include "core/input_error.h"
#include "core/numerical_error.h"
#include "core/units.h"
#include "simulator/replay.h"

namespace tailsim::workflows {

using flight_data::Maneuver;
using units::kDegree;

bool has_axis(const PipelineManeuver& m, const char* axis) {
  return m.axis == axis || m.axis == "combined";
}

double ReplayOutcome::theil_u(const std::string& channel) const {
  for (const ChannelFit& f : fits)
    if (f.channel == channel) return f.fit.theil_u;
  return NAN;
}

double ReplayOutcome::mean_theil_u(const std::vector<std::string>& channels) const {
  double sum = 0.0;
  for (const std::string& c : channels) sum += theil_u(c);
  return channels.empty() ? NAN : sum / static_cast<double>(channels.size());
}

// A replay of `measured` with `db` as the campaign says it starts; a run that leaves the
// model's range is a failed replay (its reason kept), bad input an InputError.
ReplayOutcome replay_with(const AeroDatabase& db, const Maneuver& measured,
                          const PipelineManeuver& plan, const ReplayStart& start) {
  ReplayOutcome o;
  try {
    const ManeuverReplay r = replay_record(measured, db, start);
    o.start = r.start;
    o.cg_transferred = r.cg_transferred;
    o.simulated = run_replay(db, r);
  } catch (const NumericalError& e) {
    o.failure = fmt::format("the replay left the model's range: {}", e.what());
    return o;
  } catch (const InputError& e) {
    throw e.in_file(plan.file.string());
  }
  o.fits = replay_fit(measured, o.simulated);
  return o;
}

ValidationReplay judge_replay(const PipelineManeuver& plan, bool synthetic,
                              const flight_data::Maneuver& measured, ReplayOutcome candidate,
                              ReplayOutcome reference, const PipelineCampaign& campaign) {
  ValidationReplay v{plan, synthetic, measured, std::move(candidate), std::move(reference), {},
                     {},   {},        {}};
  for (const char* axis : {"longitudinal", "lateral"}) {
    if (!has_axis(plan, axis)) continue;
    AxisMean mean{axis, campaign.mean_theil_u.at(axis), NAN, NAN, NAN};
    mean.candidate = v.candidate.mean_theil_u(mean.limit.channels);
    mean.reference = v.reference.mean_theil_u(mean.limit.channels);
    v.means.push_back(std::move(mean));
  }
  if (!v.candidate.ok()) {
    v.failures.push_back(v.candidate.failure);
    return v;
  }
  for (const AxisMean& mean : v.means) {
    const std::string channels = fmt::format("{}", fmt::join(mean.limit.channels, " "));
    // NaN (an undefined U) never passes a limit.
    if (mean.limit.max && !(mean.candidate <= *mean.limit.max))
      v.failures.push_back(fmt::format("mean Theil U over {} {:.3f} > {:.2f}", channels,
                                       mean.candidate, *mean.limit.max));
    if (mean.limit.below_reference && !(mean.candidate < mean.reference))
      v.failures.push_back(
          fmt::format("mean Theil U over {} {:.3f}, not below the reference "
                      "database's {:.3f}",
                      channels, mean.candidate, mean.reference));
  }
  for (const ChannelFit& f : v.candidate.fits) {
    ChannelValidation c{f.channel, f.fit, v.reference.theil_u(f.channel), NAN, std::nullopt};
    for (const char* axis : {"longitudinal", "lateral"}) {
      if (!has_axis(plan, axis)) continue;
      const auto limits = campaign.theil_u_max.find(axis);
      if (limits == campaign.theil_u_max.end()) continue;
      const auto limit = limits->second.find(f.channel);
      if (limit != limits->second.end())
        c.theil_u_max = std::min(c.theil_u_max.value_or(INFINITY), limit->second);
    }
    // NaN (a channel that is zero in both) never passes a limit.
    if (c.theil_u_max && !(f.fit.theil_u <= *c.theil_u_max))
      v.failures.push_back(
          fmt::format("{}: Theil U {:.3f} > {:.2f}", f.channel, f.fit.theil_u, *c.theil_u_max));
    if (f.channel == "alpha" && campaign.peaks && has_axis(plan, "longitudinal")) {
      const PeakLimits& p = *campaign.peaks;
      if (!(std::abs(f.fit.trim_error) <= p.trim_alpha))
        v.failures.push_back(fmt::format("trim alpha error {:.3f} deg > {:.2f} deg",
                                         f.fit.trim_error / kDegree, p.trim_alpha / kDegree));
      if (!(std::abs(f.fit.peak_value_error) <= p.peak_alpha))
        v.failures.push_back(fmt::format("peak alpha error {:.3f} deg > {:.2f} deg",
                                         f.fit.peak_value_error / kDegree, p.peak_alpha / kDegree));
      if (!(std::abs(f.fit.peak_time_shift) <= p.peak_time + 1e-9))
        v.failures.push_back(fmt::format("peak alpha time shift {:.2f} s > {:.2f} s",
                                         f.fit.peak_time_shift, p.peak_time));
    }
    v.channels.push_back(std::move(c));
  }
  return v;
}

ValidationReplay validate_maneuver(const PipelineManeuver& plan, bool synthetic,
                                   const Maneuver& measured, const AeroDatabase& candidate,
                                   const AeroDatabase& reference,
                                   const PipelineCampaign& campaign) {
  ReplayOutcome r = replay_with(reference, measured, plan, campaign.replay_start);
  ReplayOutcome c = replay_with(candidate, measured, plan, campaign.replay_start);
  return judge_replay(plan, synthetic, measured, std::move(c), std::move(r), campaign);
}

}  // namespace tailsim::workflows
