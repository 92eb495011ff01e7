#include "app/campaign_estimation.h"

#include <fmt/format.h>

#include <Eigen/QR>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>

#include "core/input_error.h"
#include "estimation/least_squares.h"
#include "estimation/regressor_pool.h"

namespace tailsim::cli {
namespace {

using database_builder::Estimate;
using estimation::RegressorMatrix;
using flight_data::Maneuver;
using units::kDegree;

constexpr std::array<const char*, 6> kCoefficients = {"CX", "CY", "CZ", "Cl", "Cm", "Cn"};

InputLocation in_file(const Maneuver& m, std::string channel) {
  InputLocation at;
  at.file = m.metadata().source_file;
  at.channel = std::move(channel);
  return at;
}

struct Nominal {
  double flap, ct;
  auto operator<=>(const Nominal&) const = default;
};

double round_to(double x, double step) { return std::round(x / step) * step; }

// The configuration a maneuver was flown in, from its metadata (maneuver_metadata.h).
Nominal nominal(const Maneuver& m, const CampaignEstimationOptions& o) {
  const auto& c = m.metadata().configuration;
  if (!c.flap_rad)
    throw InputError(in_file(m, "te_flap"),
                     fmt::format("maneuver '{}' does not say its flap setting",
                                 m.metadata().maneuver_id),
                     "add a te_flap channel or a metadata line '# te_flap_deg: <flap>'");
  if (!c.thrust_coefficient)
    throw InputError(in_file(m, "CT"),
                     fmt::format("maneuver '{}' does not say its thrust coefficient",
                                 m.metadata().maneuver_id),
                     "add a CT channel or a metadata line '# CT_1: <T/(qbar S)>'");
  // +0.0: a rounded -0 would print as "-0" in the totals.
  return {round_to(*c.flap_rad, o.flap_resolution) + 0.0,
          round_to(*c.thrust_coefficient, o.thrust_coefficient_resolution) + 0.0};
}

// The maneuver with the six coefficient columns: its own when it has all six, else the
// equation-error outputs of force_moment_coefficients (replacing any partial set).
Maneuver conditioned(const Maneuver& m, const estimation::CoefficientOptions& options) {
  if (std::all_of(kCoefficients.begin(), kCoefficients.end(),
                  [&](const char* c) { return m.has(c); }))
    return m;
  const auto f = estimation::force_moment_coefficients(m, options);
  std::vector<flight_data::Channel> channels;
  for (const auto& c : m.channels())
    if (std::find(kCoefficients.begin(), kCoefficients.end(), c.name) == kCoefficients.end())
      channels.push_back(c);
  const auto one = units::parse("1");
  for (const auto& [name, values] :
       {std::pair{"CX", &f.CX}, {"CY", &f.CY}, {"CZ", &f.CZ}, {"Cl", &f.Cl}, {"Cm", &f.Cm},
        {"Cn", &f.Cn}})
    channels.push_back({name, one, *values});
  return Maneuver(m.metadata(), std::move(channels));
}

// Least-squares polynomial y(x) of `order` (coefficients c_0..c_order).
std::vector<double> polynomial_fit(const std::vector<double>& x, const std::vector<double>& y,
                                   int order) {
  const auto n = static_cast<Eigen::Index>(x.size());
  Eigen::MatrixXd a(n, order + 1);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    double p = 1.0;
    for (int k = 0; k <= order; ++k, p *= x[static_cast<std::size_t>(i)]) a(i, k) = p;
    b[i] = y[static_cast<std::size_t>(i)];
  }
  const Eigen::VectorXd c = a.colPivHouseholderQr().solve(b);
  return {c.data(), c.data() + c.size()};
}

double polynomial(const std::vector<double>& c, double x) {
  double y = 0.0;
  for (auto it = c.rbegin(); it != c.rend(); ++it) y = y * x + *it;
  return y;
}

std::vector<std::string> split_product(const std::string& term) {
  std::vector<std::string> factors;
  std::size_t start = 0;
  while (true) {
    const auto star = term.find('*', start);
    factors.push_back(term.substr(start, star - start));
    if (star == std::string::npos) return factors;
    start = star + 1;
  }
}

struct ColumnSource {
  const char* column;
  const char* channel;
  const char* term;
  Estimate database_builder::TotalsAtAlpha::*point = nullptr;
  Estimate database_builder::LateralEstimates::*lateral = nullptr;
};

// Every totals column and the per-bin term it is fitted from.
std::vector<ColumnSource> column_sources() {
  using P = database_builder::TotalsAtAlpha;
  using L = database_builder::LateralEstimates;
  std::vector<ColumnSource> s = {
      {"CX", "CX", "bias", &P::cx},          {"CZ", "CZ", "bias", &P::cz},
      {"Cm", "Cm", "bias", &P::cm},          {"CZq", "CZ", "qhat", &P::cz_q},
      {"Cmq", "Cm", "qhat", &P::cm_q},       {"CZde", "CZ", "delevator", &P::cz_elevator},
      {"Cmde", "Cm", "delevator", &P::cm_elevator}};
  const std::array<std::array<Estimate L::*, 5>, 3> lateral = {{
      {&L::cy_beta, &L::cy_p, &L::cy_r, &L::cy_aileron, &L::cy_rudder},
      {&L::cl_beta, &L::cl_p, &L::cl_r, &L::cl_aileron, &L::cl_rudder},
      {&L::cn_beta, &L::cn_p, &L::cn_r, &L::cn_aileron, &L::cn_rudder}}};
  static constexpr std::array<const char*, 3> channels = {"CY", "Cl", "Cn"};
  static constexpr std::array<std::array<const char*, 5>, 3> names = {{
      {"CYbeta", "CYp", "CYr", "CYda", "CYdr"},
      {"Clbeta", "Clp", "Clr", "Clda", "Cldr"},
      {"Cnbeta", "Cnp", "Cnr", "Cnda", "Cndr"}}};
  static constexpr std::array<const char*, 5> terms = {"beta", "phat", "rhat", "aileron",
                                                       "rudder"};
  for (std::size_t e = 0; e < 3; ++e)
    for (std::size_t k = 0; k < 5; ++k)
      s.push_back({names[e][k], channels[e], terms[k], nullptr, lateral[e][k]});
  return s;
}

struct ConfigurationFit {
  ConfigurationEstimation report;
  double alpha_min, alpha_max;
};

ConfigurationFit estimate_configuration(const Nominal& nominal,
                                        const std::vector<Maneuver>& maneuvers,
                                        const std::vector<double>& breakpoints,
                                        const CampaignEstimationOptions& o) {
  const std::string where = fmt::format("configuration flap {:g} deg, CT {:g}",
                                        nominal.flap / kDegree, nominal.ct);
  ConfigurationFit out{{nominal.flap, nominal.ct, {}, {}, {}, {}}, 0.0, 0.0};
  for (const auto& m : maneuvers) out.report.maneuvers.push_back(m.metadata().maneuver_id);

  static const std::vector<std::string> kVariables = {
      "alpha", "beta", "phat", "qhat", "rhat", "elevator", "aileron", "rudder"};
  const RegressorMatrix base = estimation::build_regressors(maneuvers, kVariables);
  const Eigen::Index n = base.columns.rows();
  const Eigen::VectorXd alpha = base.columns.col(0);
  const Eigen::VectorXd elevator = base.columns.col(5);

  // Bin of every sample (lower <= alpha < upper, as aoa_bins.h), the bins' mean alpha.
  const auto& edges = o.bin_edges;
  const auto bins = static_cast<std::ptrdiff_t>(edges.size()) - 1;
  std::vector<std::ptrdiff_t> bin_of(static_cast<std::size_t>(n), -1);
  std::vector<double> sum(static_cast<std::size_t>(std::max<std::ptrdiff_t>(bins, 0)), 0.0);
  std::vector<double> count(sum.size(), 0.0);
  std::vector<double> binned_alpha, binned_elevator;
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto up = std::upper_bound(edges.begin(), edges.end(), alpha[i]) - edges.begin();
    if (up < 1 || up > bins) continue;
    const auto b = static_cast<std::size_t>(up - 1);
    bin_of[static_cast<std::size_t>(i)] = static_cast<std::ptrdiff_t>(b);
    sum[b] += alpha[i];
    count[b] += 1.0;
    binned_alpha.push_back(alpha[i]);
    binned_elevator.push_back(elevator[i]);
  }
  if (binned_alpha.size() <= static_cast<std::size_t>(o.reference_elevator_order) + 1)
    throw InputError({.channel = "alpha"},
                     fmt::format("{}: only {} samples inside the alpha bins", where,
                                 binned_alpha.size()),
                     "give maneuvers that cover the bins' alpha range (docs/estimation.md)");
  out.report.reference_elevator =
      polynomial_fit(binned_alpha, binned_elevator, o.reference_elevator_order);

  // Local variables of every sample.
  std::map<std::string, Eigen::VectorXd> local;
  Eigen::VectorXd dalpha(n), delevator(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto b = bin_of[static_cast<std::size_t>(i)];
    dalpha[i] = b < 0 ? 0.0 : alpha[i] - sum[static_cast<std::size_t>(b)] /
                                             count[static_cast<std::size_t>(b)];
    delevator[i] = elevator[i] - polynomial(out.report.reference_elevator, alpha[i]);
  }
  local["dalpha"] = dalpha;
  local["delevator"] = delevator;
  for (const char* v : {"beta", "phat", "qhat", "rhat", "aileron", "rudder"}) {
    const auto at = std::find(kVariables.begin(), kVariables.end(), v) - kVariables.begin();
    local[v] = base.columns.col(at);
  }

  for (const auto& equation : totals_equations()) {
    RegressorMatrix pool;
    pool.segments = base.segments;
    std::vector<std::string> names = equation.forced;
    names.insert(names.end(), equation.candidates.begin(), equation.candidates.end());
    pool.columns.resize(n, static_cast<Eigen::Index>(names.size()));
    for (std::size_t j = 0; j < names.size(); ++j) {
      Eigen::VectorXd column = Eigen::VectorXd::Ones(n);
      if (names[j] != "bias")
        for (const auto& factor : split_product(names[j]))
          column.array() *= local.at(factor).array();
      pool.columns.col(static_cast<Eigen::Index>(j)) = column;
    }
    pool.names = names;
    estimation::AlphaBinOptions bin_options;
    bin_options.edges = edges;
    bin_options.min_samples = o.min_samples;
    bin_options.method = estimation::BinMethod::stepwise;
    bin_options.stepwise = o.stepwise;
    bin_options.stepwise.forced = equation.forced;
    const Eigen::VectorXd z = estimation::stack_response(maneuvers, equation.channel);
    out.report.equations.push_back(
        {equation.channel, estimation::estimate_alpha_bins(pool, z, alpha, bin_options)});
  }

  out.alpha_min = -INFINITY;
  out.alpha_max = INFINITY;
  for (const auto& source : column_sources()) {
    const auto eq = std::find_if(out.report.equations.begin(), out.report.equations.end(),
                                 [&](const auto& e) { return e.channel == source.channel; });
    const auto series = estimation::term_series(eq->bins, source.term);
    auto fit = estimation::fit_breakpoints(series, estimation::curve_fit_order(source.term),
                                           breakpoints);
    if (!fit.ok()) {
      std::string bin_notes;
      for (const auto& b : eq->bins)
        if (!b.ok())
          bin_notes.append(fmt::format("; bin {:g}..{:g} deg: {}", b.lower / kDegree,
                                       b.upper / kDegree, b.message));
      throw InputError({.channel = source.column},
                       fmt::format("{}: curve fit of {} ({} term {}) over {} bins failed: {}{}",
                                   where, source.column, source.channel, source.term,
                                   series.size(), fit.message, bin_notes),
                       "give maneuvers exciting that term over more alpha bins");
    }
    // The fitted range is the data's: from the lowest sample of the lowest bin fitted to the
    // highest of the highest. The fit's own range ends at those bins' mean alpha, up to a
    // bin half-width inside the data: the builder would then extend the tables over alpha
    // the flight test covered (a narrower range made the candidate depart on the
    // estimation maneuvers trimmed near its ends; docs/campaign.md).
    const double lowest = fit.alpha_min, highest = fit.alpha_max;  // bin means
    for (const auto& b : eq->bins) {
      if (!b.ok()) continue;
      if (b.alpha_centre == lowest) fit.alpha_min = b.alpha_low;
      if (b.alpha_centre == highest) fit.alpha_max = b.alpha_high;
    }
    for (std::size_t i = 0; i < fit.breakpoints.size(); ++i)
      fit.extrapolated[i] = fit.breakpoints[i] < fit.alpha_min || fit.breakpoints[i] > fit.alpha_max;
    out.alpha_min = std::max(out.alpha_min, fit.alpha_min);
    out.alpha_max = std::min(out.alpha_max, fit.alpha_max);
    out.report.columns.push_back({source.column, source.channel, source.term, std::move(fit)});
  }
  return out;
}

}  // namespace

std::vector<TotalsEquation> totals_equations() {
  const std::vector<std::string> lateral = {"bias", "beta", "phat", "rhat", "aileron", "rudder"};
  const std::vector<std::string> lateral_candidates = {"dalpha", "beta*dalpha", "beta*beta"};
  const std::vector<std::string> longitudinal = {"bias", "dalpha", "dalpha*dalpha", "qhat",
                                                 "delevator"};
  const std::vector<std::string> longitudinal_candidates = {"dalpha*qhat", "dalpha*delevator",
                                                            "beta*beta"};
  return {{"CX", {"bias", "dalpha", "dalpha*dalpha"}, {"qhat", "delevator"}},
          {"CZ", longitudinal, longitudinal_candidates},
          {"Cm", longitudinal, longitudinal_candidates},
          {"CY", lateral, lateral_candidates},
          {"Cl", lateral, lateral_candidates},
          {"Cn", lateral, lateral_candidates}};
}

CampaignEstimation estimate_campaign_totals(const std::vector<Maneuver>& maneuvers,
                                            const CampaignEstimationOptions& o) {
  CampaignEstimation result;
  std::map<Nominal, std::vector<Maneuver>> groups;
  for (const auto& m : maneuvers) {
    const Nominal key = nominal(m, o);
    const auto ice = m.metadata().configuration.ice;
    if (ice == flight_data::IceState::unknown)
      throw InputError(in_file(m, "ice"),
                       fmt::format("maneuver '{}' does not say whether the tail was iced",
                                   m.metadata().maneuver_id),
                       "add a metadata line '# ice: clean' (or iced)");
    if (ice != o.ice) {
      result.skipped.push_back(
          fmt::format("{}: ice {}", m.metadata().source_file, flight_data::to_string(ice)));
      continue;
    }
    groups[key].push_back(conditioned(m, o.coefficients));
  }
  if (groups.empty())
    throw InputError({.channel = "ice"},
                     fmt::format("no maneuver with ice state {}", flight_data::to_string(o.ice)),
                     "give maneuvers flown in that ice state");

  std::vector<double> breakpoints;
  for (const double a : estimation::standard_alpha_breakpoints())
    if (a >= o.bin_edges.front() - 1e-12 && a <= o.bin_edges.back() + 1e-12)
      breakpoints.push_back(a);

  auto& totals = result.totals;
  totals.source = o.source;
  totals.cx_includes_thrust = true;  // measured CX: aerodynamic plus propulsive
  const auto sources = column_sources();
  for (const auto& [key, group] : groups) {
    ConfigurationFit fit = estimate_configuration(key, group, breakpoints, o);
    database_builder::TotalsConfiguration c;
    c.flap = key.flap;
    c.thrust_coefficient = key.ct;
    c.alpha_min = fit.alpha_min;
    c.alpha_max = fit.alpha_max;
    for (std::size_t j = 0; j < breakpoints.size(); ++j) {
      database_builder::TotalsAtAlpha p;
      p.alpha = breakpoints[j];
      p.elevator = polynomial(fit.report.reference_elevator, p.alpha);
      for (std::size_t s = 0; s < sources.size(); ++s) {
        const auto& f = fit.report.columns[s].fit;
        const Estimate e{f.values[j], f.std_errors[j]};
        if (sources[s].point) p.*(sources[s].point) = e;
        else p.lateral.*(sources[s].lateral) = e;
      }
      c.points.push_back(p);
    }
    totals.configurations.push_back(std::move(c));
    result.configurations.push_back(std::move(fit.report));
  }
  database_builder::validate(totals);
  return result;
}

}  // namespace tailsim::cli
