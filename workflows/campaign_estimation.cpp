#include "workflows/campaign_estimation.h"

#include <fmt/format.h>

#include <Eigen/QR>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>
#include <utility>

#include "core/input_error.h"
#include "estimation/least_squares.h"
#include "estimation/regressor_pool.h"

namespace tailsim::workflows {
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
    throw InputError(
        in_file(m, "te_flap"),
        fmt::format("maneuver '{}' does not say its flap setting", m.metadata().maneuver_id),
        "add a te_flap channel or a metadata line '# te_flap_deg: <flap>'");
  if (!c.thrust_coefficient)
    throw InputError(
        in_file(m, "CT"),
        fmt::format("maneuver '{}' does not say its thrust coefficient", m.metadata().maneuver_id),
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
  for (const auto& [name, values] : {std::pair{"CX", &f.CX},
                                     {"CY", &f.CY},
                                     {"CZ", &f.CZ},
                                     {"Cl", &f.Cl},
                                     {"Cm", &f.Cm},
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
  std::vector<ColumnSource> s = {{"CX", "CX", "bias", &P::cx},
                                 {"CZ", "CZ", "bias", &P::cz},
                                 {"Cm", "Cm", "bias", &P::cm},
                                 {"CZq", "CZ", "qhat", &P::cz_q},
                                 {"Cmq", "Cm", "qhat", &P::cm_q},
                                 {"CZde", "CZ", "delevator", &P::cz_elevator},
                                 {"Cmde", "Cm", "delevator", &P::cm_elevator}};
  const std::array<std::array<Estimate L::*, 5>, 3> lateral = {
      {{&L::cy_beta, &L::cy_p, &L::cy_r, &L::cy_aileron, &L::cy_rudder},
       {&L::cl_beta, &L::cl_p, &L::cl_r, &L::cl_aileron, &L::cl_rudder},
       {&L::cn_beta, &L::cn_p, &L::cn_r, &L::cn_aileron, &L::cn_rudder}}};
  static constexpr std::array<const char*, 3> channels = {"CY", "Cl", "Cn"};
  static constexpr std::array<std::array<const char*, 5>, 3> names = {
      {{"CYbeta", "CYp", "CYr", "CYda", "CYdr"},
       {"Clbeta", "Clp", "Clr", "Clda", "Cldr"},
       {"Cnbeta", "Cnp", "Cnr", "Cnda", "Cndr"}}};
  static constexpr std::array<const char*, 5> terms = {"beta", "phat", "rhat", "aileron", "rudder"};
  for (std::size_t e = 0; e < 3; ++e)
    for (std::size_t k = 0; k < 5; ++k)
      s.push_back({names[e][k], channels[e], terms[k], nullptr, lateral[e][k]});
  return s;
}

struct ConfigurationFit {
  ConfigurationEstimation report;
  double alpha_min, alpha_max;
};

// The curve fits' highest order plus one: the bins a configuration needs for them (4).
const int kCurveFitBins = estimation::curve_fit_order("bias") + 1;

// The largest breakpoint <= alpha (above = false) or the smallest >= alpha (true); the end
// breakpoint when none is.
double enclosing_breakpoint(const std::vector<double>& breakpoints, double alpha, bool above) {
  if (above) {
    const auto it = std::lower_bound(breakpoints.begin(), breakpoints.end(), alpha);
    return it == breakpoints.end() ? breakpoints.back() : *it;
  }
  const auto it = std::upper_bound(breakpoints.begin(), breakpoints.end(), alpha);
  return it == breakpoints.begin() ? breakpoints.front() : *(it - 1);
}

// The column `term` of a local model (one bin) at every breakpoint: the coefficient of the
// term (the constant for "bias") as the polynomial in dalpha = alpha - (the bin's mean
// alpha) that the model's terms make with the other local variables at their reference
// (delevator, qhat, beta, ... = 0), e.g. qhat + dalpha*qhat dalpha. Standard errors from
// the corrected covariance (g' C g). The range [lo, hi]; breakpoints outside it are
// extrapolated.
estimation::BreakpointFit local_column(const estimation::AlphaBin& bin,
                                       const std::vector<std::string>& summed,
                                       const std::vector<double>& breakpoints, double lo,
                                       double hi) {
  const auto& terms = bin.fit.terms;
  const Eigen::MatrixXd& cov =
      bin.fit.covariance_corrected.size() > 0 ? bin.fit.covariance_corrected : bin.fit.covariance;
  // Power of dalpha of each model term that belongs to the column (the sum of the columns
  // of `summed`: a slope that is the sum of two terms' coefficients), -1 for the others.
  std::vector<int> power(terms.size(), -1);
  int order = 0;
  for (const std::string& term : summed)
    for (std::size_t i = 0; i < terms.size(); ++i) {
      int dalpha = 0, own = 0, other = 0;
      if (terms[i].name != "bias")
        for (const auto& factor : split_product(terms[i].name))
          (factor == "dalpha" ? dalpha : factor == term ? own : other) += 1;
      if (other == 0 && own == (term == "bias" ? 0 : 1)) {
        power[i] = dalpha;
        order = std::max(order, dalpha);
      }
    }
  estimation::BreakpointFit f;
  f.order = order;
  f.alpha_min = lo;
  f.alpha_max = hi;
  f.breakpoints = breakpoints;
  f.coefficients = Eigen::VectorXd::Zero(order + 1);
  const double centre = bin.alpha_centre;
  for (std::size_t i = 0; i < terms.size(); ++i) {
    if (power[i] < 0) continue;
    // value (alpha - centre)^k, expanded in powers of alpha (k <= 2 here, any k works).
    double binomial = 1.0;
    for (int j = 0; j <= power[i]; ++j) {
      f.coefficients[j] += terms[i].value * binomial * std::pow(-centre, power[i] - j);
      binomial = binomial * (power[i] - j) / (j + 1);
    }
  }
  for (const double a : breakpoints) {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(terms.size()));
    double value = 0.0;
    for (std::size_t i = 0; i < terms.size(); ++i)
      if (power[i] >= 0) {
        g[static_cast<Eigen::Index>(i)] = std::pow(a - centre, power[i]);
        value += terms[i].value * g[static_cast<Eigen::Index>(i)];
      }
    f.values.push_back(value);
    f.std_errors.push_back(std::sqrt(std::max(0.0, g.dot(cov * g))));
    f.extrapolated.push_back(a < bin.alpha_low || a > bin.alpha_high);
  }
  return f;
}

// The trim line delta_e(alpha) = c0 + c1 alpha of a Cm model (one bin, delevator about the
// constant `reference`): Cm = b + a dalpha + d (delta_e - reference) = 0. Nothing when the
// elevator term is not 3 sigma from zero.
std::optional<std::vector<double>> trim_line(const estimation::AlphaBin& bin, double reference) {
  if (!bin.ok()) return std::nullopt;
  double b = 0.0, a = 0.0, d = 0.0, sigma = 0.0;
  for (const auto& t : bin.fit.terms) {
    if (t.name == "bias") b = t.value;
    if (t.name == "dalpha") a = t.value;
    if (t.name == "delevator") {
      d = t.value;
      sigma = t.std_error_corrected > 0.0 ? t.std_error_corrected : t.std_error;
    }
  }
  if (!(std::abs(d) > 3.0 * sigma)) return std::nullopt;
  return std::vector<double>{reference - b / d + a / d * bin.alpha_centre, -a / d};
}

// The configuration's estimates of the equations in `channels` from `maneuvers`.
ConfigurationFit estimate_configuration(const Nominal& nominal,
                                        const std::vector<Maneuver>& maneuvers,
                                        const std::vector<double>& breakpoints,
                                        const CampaignEstimationOptions& o,
                                        const std::vector<std::string>& channels) {
  const auto wanted = [&](const std::string& channel) {
    return std::find(channels.begin(), channels.end(), channel) != channels.end();
  };
  const std::string where =
      fmt::format("configuration flap {:g} deg, CT {:g}", nominal.flap / kDegree, nominal.ct);
  ConfigurationFit out{};
  out.report.flap = nominal.flap;
  out.report.thrust_coefficient = nominal.ct;
  for (const auto& m : maneuvers) out.report.maneuvers.push_back(m.metadata().maneuver_id);

  static const std::vector<std::string> kVariables = {"alpha", "beta",     "phat",    "qhat",
                                                      "rhat",  "elevator", "aileron", "rudder"};
  const RegressorMatrix base = estimation::build_regressors(maneuvers, kVariables);
  const Eigen::Index n = base.columns.rows();
  const Eigen::VectorXd alpha = base.columns.col(0);
  const Eigen::VectorXd elevator = base.columns.col(5);

  // Bins of the standard edges that hold enough samples: fewer than a curve fit needs, and
  // the configuration gets one local model over the range its data cover (one bin).
  std::size_t populated = 0;
  {
    std::vector<long> in_bin(o.bin_edges.size() - 1, 0);
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto up =
          std::upper_bound(o.bin_edges.begin(), o.bin_edges.end(), alpha[i]) - o.bin_edges.begin();
      if (up >= 1 && up < static_cast<std::ptrdiff_t>(o.bin_edges.size()))
        ++in_bin[static_cast<std::size_t>(up - 1)];
    }
    for (const long c : in_bin) populated += c >= o.min_samples ? 1 : 0;
  }
  const bool local_model = populated < static_cast<std::size_t>(kCurveFitBins);
  out.report.local_model = local_model;
  const std::vector<double> edges =
      local_model ? std::vector<double>{o.bin_edges.front(), o.bin_edges.back()} : o.bin_edges;

  // Bin of every sample (lower <= alpha < upper, as aoa_bins.h), the bins' mean alpha.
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
  // One speed's doublets tie elevator to alpha by the dynamics, not by trim: a local model
  // takes the reference elevator constant (its mean).
  const int elevator_order = local_model ? 0 : o.reference_elevator_order;
  if (binned_alpha.size() <= static_cast<std::size_t>(elevator_order) + 1)
    throw InputError(
        {.channel = "alpha"},
        fmt::format("{}: only {} samples inside the alpha bins", where, binned_alpha.size()),
        "give maneuvers that cover the bins' alpha range (docs/estimation.md)");
  out.report.covered_alpha_min = *std::min_element(binned_alpha.begin(), binned_alpha.end());
  out.report.covered_alpha_max = *std::max_element(binned_alpha.begin(), binned_alpha.end());

  // Local variables of every sample (delevator about the reference elevator).
  std::map<std::string, Eigen::VectorXd> local;
  Eigen::VectorXd dalpha(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto b = bin_of[static_cast<std::size_t>(i)];
    dalpha[i] =
        b < 0 ? 0.0
              : alpha[i] - sum[static_cast<std::size_t>(b)] / count[static_cast<std::size_t>(b)];
  }
  // A local model whose elevator samples lie on both sides of zero (a tenth of them at
  // least on each) is offered the deflection past zero on the side away from the reference
  // elevator: the tail's effectiveness may differ trailing edge up and down (its 3-D tables
  // do: docs/estimation.md), and the data say whether it does.
  const auto on_each_side = [&] {
    const auto up = std::count_if(binned_elevator.begin(), binned_elevator.end(),
                                  [](double e) { return e < 0.0; });
    const auto down = std::count_if(binned_elevator.begin(), binned_elevator.end(),
                                    [](double e) { return e > 0.0; });
    return 10 * std::min(up, down) >= static_cast<long>(binned_elevator.size());
  };
  const bool side_tested = local_model && wanted("Cm") && on_each_side();
  bool other_down = true;  // the side away from the reference elevator (its mean)
  const auto set_reference_elevator = [&](std::vector<double> polynomial_in_alpha) {
    out.report.reference_elevator = std::move(polynomial_in_alpha);
    Eigen::VectorXd delevator(n), other(n);
    double mean = 0.0;
    for (const double a : binned_alpha) mean += polynomial(out.report.reference_elevator, a);
    other_down = mean <= 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double ref = polynomial(out.report.reference_elevator, alpha[i]);
      delevator[i] = elevator[i] - ref;
      other[i] = other_down ? std::max(elevator[i], 0.0) - std::max(ref, 0.0)
                            : std::min(elevator[i], 0.0) - std::min(ref, 0.0);
    }
    local["delevator"] = delevator;
    local["delevator_other"] = other;
  };
  set_reference_elevator(polynomial_fit(binned_alpha, binned_elevator, elevator_order));
  local["dalpha"] = dalpha;
  for (const char* v : {"beta", "phat", "qhat", "rhat", "aileron", "rudder"}) {
    const auto at = std::find(kVariables.begin(), kVariables.end(), v) - kVariables.begin();
    local[v] = base.columns.col(at);
  }

  const auto fit_equation = [&](const TotalsEquation& equation) {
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
    return EquationBins{equation.channel,
                        estimation::estimate_alpha_bins(pool, z, alpha, bin_options)};
  };
  std::vector<TotalsEquation> equations =
      local_model ? local_totals_equations() : totals_equations();
  if (side_tested)
    for (TotalsEquation& e : equations)
      if (e.channel == "CZ" || e.channel == "Cm") e.candidates.push_back("delevator_other");
  // A local model's reference elevator is its own trim line: one speed's doublets say
  // nothing of trim at other alpha, the fitted Cm does (Cm = 0 along
  // delta_e = mean - (Cm_bias + Cm_dalpha dalpha) / Cm_delevator). The tail is separated
  // along it, as the trim elevator of a multi-speed campaign.
  if (local_model && wanted("Cm")) {
    const auto cm = std::find_if(equations.begin(), equations.end(),
                                 [](const TotalsEquation& e) { return e.channel == "Cm"; });
    const EquationBins first = fit_equation(*cm);
    if (const std::optional<std::vector<double>> trim =
            trim_line(first.bins.front(), out.report.reference_elevator.front()))
      set_reference_elevator(*trim);
  }
  for (const auto& equation : equations)
    if (wanted(equation.channel)) out.report.equations.push_back(fit_equation(equation));

  out.alpha_min = -INFINITY;
  out.alpha_max = INFINITY;
  if (local_model) {
    // The local model's range: the breakpoints that enclose the covered alpha range (the
    // builder needs breakpoints, and the model is extrapolated at most to the next one).
    const double lo = enclosing_breakpoint(breakpoints, out.report.covered_alpha_min, false);
    const double hi = enclosing_breakpoint(breakpoints, out.report.covered_alpha_max, true);
    for (const auto& source : column_sources()) {
      if (!wanted(source.channel)) continue;
      const auto eq = std::find_if(out.report.equations.begin(), out.report.equations.end(),
                                   [&](const auto& e) { return e.channel == source.channel; });
      const estimation::AlphaBin& bin = eq->bins.front();
      if (!bin.ok())
        throw InputError({.channel = source.column},
                         fmt::format("{}: the local model of {} over alpha {:.2f}..{:.2f} deg "
                                     "failed: {}",
                                     where, source.channel, out.report.covered_alpha_min / kDegree,
                                     out.report.covered_alpha_max / kDegree, bin.message),
                         "give maneuvers that excite every term of the equation");
      out.report.columns.push_back({source.column, source.channel, source.term,
                                    local_column(bin, {source.term}, breakpoints, lo, hi)});
    }
    if (side_tested) {
      const auto cm = std::find_if(out.report.equations.begin(), out.report.equations.end(),
                                   [](const auto& e) { return e.channel == "Cm"; });
      const estimation::AlphaBin& bin = cm->bins.front();
      const std::vector<std::string> own{"delevator"}, both{"delevator", "delevator_other"};
      // delevator's coefficient is the slope on the reference elevator's side.
      out.report.elevator_sides = {
          {"Cmde_up", "Cm", "delevator",
           local_column(bin, other_down ? own : both, breakpoints, lo, hi)},
          {"Cmde_down", "Cm", "delevator",
           local_column(bin, other_down ? both : own, breakpoints, lo, hi)}};
    }
    out.alpha_min = lo;
    out.alpha_max = hi;
    return out;
  }
  for (const auto& source : column_sources()) {
    if (!wanted(source.channel)) continue;
    const auto eq = std::find_if(out.report.equations.begin(), out.report.equations.end(),
                                 [&](const auto& e) { return e.channel == source.channel; });
    const auto series = estimation::term_series(eq->bins, source.term);
    auto fit =
        estimation::fit_breakpoints(series, estimation::curve_fit_order(source.term), breakpoints);
    if (!fit.ok()) {
      std::string bin_notes;
      for (const auto& b : eq->bins)
        if (!b.ok())
          bin_notes.append(fmt::format("; bin {:g}..{:g} deg: {}", b.lower / kDegree,
                                       b.upper / kDegree, b.message));
      throw InputError({.channel = source.column},
                       fmt::format("{}: curve fit of {} ({} term {}) over {} bins failed: {}{}",
                                   where, source.column, source.channel, source.term, series.size(),
                                   fit.message, bin_notes),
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
      fit.extrapolated[i] =
          fit.breakpoints[i] < fit.alpha_min || fit.breakpoints[i] > fit.alpha_max;
    out.alpha_min = std::max(out.alpha_min, fit.alpha_min);
    out.alpha_max = std::min(out.alpha_max, fit.alpha_max);
    out.report.columns.push_back({source.column, source.channel, source.term, std::move(fit)});
  }
  return out;
}

const std::vector<std::string> kLongitudinal = {"CX", "CZ", "Cm"};
const std::vector<std::string> kLateral = {"CY", "Cl", "Cn"};
const std::vector<std::string> kAllEquations = {"CX", "CZ", "Cm", "CY", "Cl", "Cn"};

// The configuration's estimates: every equation from every maneuver when each informs both
// axes; else the longitudinal equations from the maneuvers that inform them and the
// lateral ones from theirs, merged (the reference elevator and report rows from the
// longitudinal part, the alpha range the intersection).
ConfigurationFit estimate_configuration(const Nominal& nominal,
                                        const std::vector<Maneuver>& maneuvers,
                                        const std::vector<ManeuverAxes>& axes,
                                        const std::vector<double>& breakpoints,
                                        const CampaignEstimationOptions& o) {
  if (std::all_of(axes.begin(), axes.end(), [](ManeuverAxes a) { return a == ManeuverAxes::both; }))
    return estimate_configuration(nominal, maneuvers, breakpoints, o, kAllEquations);
  const auto subset = [&](ManeuverAxes skip) {
    std::vector<Maneuver> s;
    for (std::size_t i = 0; i < maneuvers.size(); ++i)
      if (axes[i] != skip) s.push_back(maneuvers[i]);
    if (s.empty())
      throw InputError({.channel = "axis"},
                       fmt::format("configuration flap {:g} deg, CT {:g}: no {} maneuver to "
                                   "estimate the {} equations from",
                                   nominal.flap / kDegree, nominal.ct,
                                   skip == ManeuverAxes::lateral ? "longitudinal" : "lateral",
                                   skip == ManeuverAxes::lateral ? "CX CZ Cm" : "CY Cl Cn"),
                       "add maneuvers exciting that axis in this configuration");
    return s;
  };
  ConfigurationFit out =
      estimate_configuration(nominal, subset(ManeuverAxes::lateral), breakpoints, o, kLongitudinal);
  ConfigurationFit lat =
      estimate_configuration(nominal, subset(ManeuverAxes::longitudinal), breakpoints, o, kLateral);
  out.report.maneuvers.clear();
  for (const auto& m : maneuvers) out.report.maneuvers.push_back(m.metadata().maneuver_id);
  out.report.local_model = out.report.local_model || lat.report.local_model;
  out.report.covered_alpha_min =
      std::max(out.report.covered_alpha_min, lat.report.covered_alpha_min);
  out.report.covered_alpha_max =
      std::min(out.report.covered_alpha_max, lat.report.covered_alpha_max);
  for (auto& e : lat.report.equations) out.report.equations.push_back(std::move(e));
  for (auto& c : lat.report.columns) out.report.columns.push_back(std::move(c));
  out.alpha_min = std::max(out.alpha_min, lat.alpha_min);
  out.alpha_max = std::min(out.alpha_max, lat.alpha_max);
  return out;
}

}  // namespace

std::vector<TotalsEquation> local_totals_equations() {
  std::vector<TotalsEquation> e = totals_equations();
  for (TotalsEquation& q : e) {
    const auto square = std::find(q.forced.begin(), q.forced.end(), "dalpha*dalpha");
    if (square == q.forced.end()) continue;
    q.forced.erase(square);
    q.candidates.insert(q.candidates.begin(), "dalpha*dalpha");
  }
  return e;
}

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
                                            const CampaignEstimationOptions& o,
                                            const std::vector<ManeuverAxes>& axes) {
  if (!axes.empty() && axes.size() != maneuvers.size())
    throw std::invalid_argument("estimate_campaign_totals: one axes entry per maneuver");
  CampaignEstimation result;
  std::map<Nominal, std::vector<Maneuver>> groups;
  std::map<Nominal, std::vector<ManeuverAxes>> group_axes;
  for (std::size_t i = 0; i < maneuvers.size(); ++i) {
    const Maneuver& m = maneuvers[i];
    const Nominal key = nominal(m, o);
    const auto ice = m.metadata().configuration.ice;
    if (!ice)
      throw InputError(in_file(m, "ice"),
                       fmt::format("maneuver '{}' does not say whether the tail was iced",
                                   m.metadata().maneuver_id),
                       "add a metadata line '# ice: clean' (or iced)");
    if (*ice != o.ice) {
      result.skipped.push_back(
          fmt::format("{}: ice {}", m.metadata().source_file, flight_data::to_string(ice)));
      continue;
    }
    groups[key].push_back(conditioned(m, o.coefficients));
    group_axes[key].push_back(axes.empty() ? ManeuverAxes::both : axes[i]);
  }
  if (groups.empty())
    throw InputError({.channel = "ice"},
                     fmt::format("no maneuver with ice state {}", to_string(o.ice)),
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
    ConfigurationFit fit = estimate_configuration(key, group, group_axes.at(key), breakpoints, o);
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
        if (sources[s].point)
          p.*(sources[s].point) = e;
        else
          p.lateral.*(sources[s].lateral) = e;
      }
      if (const auto& sides = fit.report.elevator_sides; !sides.empty())
        p.elevator_sides =
            database_builder::ElevatorSides{{sides[0].fit.values[j], sides[0].fit.std_errors[j]},
                                            {sides[1].fit.values[j], sides[1].fit.std_errors[j]}};
      c.points.push_back(p);
    }
    totals.configurations.push_back(std::move(c));
    result.configurations.push_back(std::move(fit.report));
  }
  database_builder::validate(totals);
  return result;
}

}  // namespace tailsim::workflows
