#include "workflows/risk_analysis.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>

#include "core/input_error.h"
#include "core/numerical_error.h"
#include "simulator/batch.h"
#include "simulator/tail_limits.h"
#include "simulator/vn_diagram.h"
#include "workflows/rank_correlation.h"

namespace tailsim::workflows {
namespace {

PointOutcome assessed_point(const AeroDatabase& db, const simulator::PushoverRequest& r,
                            const simulator::TailLimitSchedule& limits,
                            const simulator::PushoverCriteria& criteria) {
  PointOutcome o;
  try {
    const simulator::PushoverRun run = simulator::run_pushover(db, r);
    const simulator::PushoverAssessment a = simulator::assess_pushover(db, run, limits, criteria);
    if (!a.trimmed) return o;
    o.assessed = true;
    o.tail_stall = a.tail_stall;
    o.hinge_break = a.hinge_break;
    o.lightening = a.lightening;
    o.divergent = a.divergent;
    o.stall_margin = a.min_alpha_tail - a.stall_alpha_tail;
  } catch (const InputError&) {  // a request outside this realisation's model
    o = PointOutcome{};
  } catch (const NumericalError&) {
    o = PointOutcome{};
  }
  return o;
}

// The V-n's tail-stall limit at the request's condition, level flight (CT free).
void add_vn(const AeroDatabase& db, const simulator::PushoverRequest& r, PointOutcome& o) {
  using simulator::VnStatus;
  simulator::VnOptions options;
  options.altitude = r.altitude;
  options.mass = r.loadings.at(r.weight_lb);
  options.circuit = r.circuit;
  options.ice = r.ice;
  try {
    simulator::VnCondition condition;  // thrust_coefficient unset: level flight, CT free
    condition.flap = r.flap;
    condition.calibrated_airspeed = r.calibrated_airspeed;
    const simulator::VnPoint p = simulator::vn_point(db, condition, options);
    const VnStatus s = p.stall.status;
    if (s == VnStatus::no_trim || s == VnStatus::no_convergence) return;
    o.vn_assessed = true;
    o.vn_tail_stall =
        (s == VnStatus::reached || s == VnStatus::at_trim) && p.stall.nz >= r.profile.target_nz;
  } catch (const InputError&) {
  } catch (const NumericalError&) {}
}

Probability probability(std::size_t events, std::size_t assessed) {
  return {events, assessed == 0 ? 0.0 : static_cast<double>(events) / static_cast<double>(assessed),
          wilson_interval(events, assessed)};
}

}  // namespace

SampleOutcome run_risk_sample(const AeroDatabase& nominal, const RiskRequest& request,
                              std::uint64_t sample) {
  SampleOutcome out;
  out.inputs = draw_inputs(request.model, correlation_factor(request.model), request.seed, sample);
  const AeroDatabase db = realised_database(nominal, out.inputs);
  const simulator::TailLimitSchedule clean =
      simulator::tail_limit_schedule(db.tail(IceState::clean));
  const simulator::TailLimitSchedule iced = simulator::tail_limit_schedule(db.tail(IceState::iced));
  out.points.reserve(request.points.size());
  for (simulator::PushoverRequest r : request.points) {
    r.weight_lb = realised_weight(r.weight_lb, out.inputs);
    PointOutcome o =
        assessed_point(db, r, r.ice == IceState::clean ? clean : iced, request.criteria);
    add_vn(db, r, o);
    out.points.push_back(o);
  }
  return out;
}

std::vector<SampleOutcome> run_risk_samples(const AeroDatabase& nominal, const RiskRequest& request,
                                            std::uint64_t first, std::size_t count,
                                            unsigned threads) {
  return simulator::parallel_map(
      count, [&](std::size_t k) { return run_risk_sample(nominal, request, first + k); }, threads);
}

std::size_t packed_size(std::size_t points) { return kUncertainInputs + 8 * points; }

void pack(const SampleOutcome& o, std::vector<double>& out) {
  out.insert(out.end(), o.inputs.begin(), o.inputs.end());
  const auto flag = [](bool b) { return b ? 1.0 : 0.0; };
  for (const PointOutcome& p : o.points) {
    out.push_back(flag(p.assessed));
    out.push_back(flag(p.tail_stall));
    out.push_back(flag(p.hinge_break));
    out.push_back(flag(p.lightening));
    out.push_back(flag(p.divergent));
    out.push_back(p.stall_margin);
    out.push_back(flag(p.vn_assessed));
    out.push_back(flag(p.vn_tail_stall));
  }
}

SampleOutcome unpack(std::span<const double> v, std::size_t points) {
  if (v.size() != packed_size(points))
    throw std::invalid_argument("unpack: the packed sample has the wrong length");
  SampleOutcome o;
  std::copy_n(v.begin(), kUncertainInputs, o.inputs.begin());
  for (std::size_t k = 0; k < points; ++k) {
    const double* p = v.data() + kUncertainInputs + 8 * k;
    o.points.push_back({p[0] != 0.0, p[1] != 0.0, p[2] != 0.0, p[3] != 0.0, p[4] != 0.0, p[5],
                        p[6] != 0.0, p[7] != 0.0});
  }
  return o;
}

std::vector<PointRisk> summarise_risk(std::span<const SampleOutcome> outcomes, std::size_t points) {
  std::vector<PointRisk> out;
  for (std::size_t k = 0; k < points; ++k) {
    std::size_t assessed = 0, stall = 0, hinge = 0, light = 0, diverge = 0, vn = 0, vn_stall = 0;
    std::vector<double> margin;
    std::array<std::vector<double>, kUncertainInputs> inputs;
    for (const SampleOutcome& s : outcomes) {
      const PointOutcome& p = s.points.at(k);
      vn += p.vn_assessed ? 1 : 0;
      vn_stall += p.vn_assessed && p.vn_tail_stall ? 1 : 0;
      if (!p.assessed) continue;
      ++assessed;
      stall += p.tail_stall ? 1 : 0;
      hinge += p.hinge_break ? 1 : 0;
      light += p.lightening ? 1 : 0;
      diverge += p.divergent ? 1 : 0;
      margin.push_back(p.stall_margin);
      for (std::size_t i = 0; i < kUncertainInputs; ++i) inputs[i].push_back(s.inputs[i]);
    }
    PointRisk r;
    r.assessed = assessed;
    r.tail_stall = probability(stall, assessed);
    r.hinge_break = probability(hinge, assessed);
    r.lightening = probability(light, assessed);
    r.divergence = probability(diverge, assessed);
    r.vn_assessed = vn;
    r.vn_tail_stall = probability(vn_stall, vn);
    for (std::size_t i = 0; i < kUncertainInputs; ++i)
      r.drivers.push_back(
          {static_cast<UncertainInput>(i), workflows::rank_correlation(inputs[i], margin)});
    std::stable_sort(r.drivers.begin(), r.drivers.end(), [](const Driver& a, const Driver& b) {
      if (!a.rank_correlation || !b.rank_correlation)
        return a.rank_correlation.has_value() && !b.rank_correlation.has_value();
      return std::abs(*a.rank_correlation) > std::abs(*b.rank_correlation);
    });
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace tailsim::workflows
