#include "estimation/regressor_pool.h"

#include "core/input_error.h"
#include "core/units.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>

namespace tailsim::estimation {
namespace {

constexpr std::array<std::string_view, 9> kVariables = {
    "alpha", "beta", "phat", "qhat", "rhat", "elevator", "aileron", "rudder", "flap"};

[[noreturn]] void bad_term(const std::string& text, const std::string& problem) {
  InputLocation where;
  where.channel = text;
  throw InputError(where, problem,
                   "write bias, one of alpha beta phat qhat rhat elevator aileron rudder flap, "
                   "a power like alpha^2, a spline like (alpha-5deg)+, or a product of "
                   "these joined by '*'");
}

bool is_variable(std::string_view name) {
  return std::find(kVariables.begin(), kVariables.end(), name) != kVariables.end();
}

TermFactor parse_factor(const std::string& term, std::string_view text) {
  TermFactor factor;
  if (text.starts_with('(')) {
    // (variable-k)+ or (variable+k)+, k optionally in deg.
    if (!text.ends_with(")+")) bad_term(term, "a spline must end in ')+'");
    std::string_view inner = text.substr(1, text.size() - 3);
    const auto sign = inner.find_first_of("+-");
    if (sign == std::string_view::npos || sign == 0) {
      bad_term(term, "a spline needs a variable and a knot, like (alpha-5deg)+");
    }
    factor.variable = std::string(inner.substr(0, sign));
    std::string_view number = inner.substr(sign + 1);
    const bool degrees = number.ends_with("deg");
    if (degrees) number.remove_suffix(3);
    double k = 0.0;
    const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), k);
    if (ec != std::errc{} || end != number.data() + number.size() || number.empty()) {
      bad_term(term, "knot '" + std::string(number) + "' is not a number");
    }
    if (degrees) k = units::deg_to_rad(k);
    factor.knot = inner[sign] == '-' ? k : -k;
  } else {
    const auto caret = text.find('^');
    factor.variable = std::string(text.substr(0, caret));
    if (caret != std::string_view::npos) {
      const std::string_view digits = text.substr(caret + 1);
      const auto [end, ec] =
          std::from_chars(digits.data(), digits.data() + digits.size(), factor.power);
      if (ec != std::errc{} || end != digits.data() + digits.size() || factor.power < 2 ||
          factor.power > 9) {
        bad_term(term, "power '" + std::string(digits) + "' is not an integer 2..9");
      }
    }
  }
  if (!is_variable(factor.variable)) {
    bad_term(term, "unknown variable '" + factor.variable + "'");
  }
  return factor;
}

[[noreturn]] void missing(const flight_data::Maneuver& m, const std::string& problem,
                          const std::string& fix) {
  InputLocation where;
  where.file = m.metadata().source_file;
  throw InputError(where, "maneuver " + m.metadata().maneuver_id + ": " + problem, fix);
}

Eigen::VectorXd channel(const flight_data::Maneuver& m, std::string_view name) {
  const auto values = m.values(name);
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

// A non-dimensional rate: the record's own channel, else rate · length / 2V.
Eigen::VectorXd rate(const flight_data::Maneuver& m, const std::string& name,
                     const std::string& rate_channel, bool chord, const PoolOptions& options) {
  if (m.has(name)) return channel(m, name);
  const auto& geometry = options.geometry ? options.geometry : m.metadata().reference_geometry;
  if (!geometry) {
    missing(m, "no '" + name + "' channel and no reference geometry to compute it",
            "add the " + name + " channel, or the span and chord (S, b, cbar) to the file");
  }
  const double length = chord ? geometry->chord_m : geometry->span_m;
  return channel(m, rate_channel).cwiseProduct(channel(m, "V").cwiseInverse()) * (length / 2.0);
}

Eigen::VectorXd variable(const flight_data::Maneuver& m, const std::string& name,
                         const PoolOptions& options) {
  if (name == "phat") return rate(m, name, "p", false, options);
  if (name == "qhat") return rate(m, name, "q", true, options);
  if (name == "rhat") return rate(m, name, "r", false, options);
  if (name == "flap") {
    if (m.has("te_flap")) return channel(m, "te_flap");
    const auto flap = m.metadata().configuration.flap_rad;
    if (!flap) {
      missing(m, "no te_flap channel and no configured flap deflection",
              "add a te_flap channel or a 'te_flap' metadata entry");
    }
    return Eigen::VectorXd::Constant(static_cast<Eigen::Index>(m.samples()), *flap);
  }
  return channel(m, name);
}

Eigen::VectorXd term_column(const flight_data::Maneuver& m, const Term& term,
                            const PoolOptions& options) {
  Eigen::VectorXd column = Eigen::VectorXd::Ones(static_cast<Eigen::Index>(m.samples()));
  for (const auto& f : term.factors) {
    Eigen::ArrayXd x = variable(m, f.variable, options).array();
    if (f.knot) x = (x - *f.knot).max(0.0);
    column.array() *= x.pow(static_cast<double>(f.power));
  }
  return column;
}

}  // namespace

Term parse_term(std::string_view text) {
  std::string compact;
  for (char c : text) {
    if (c != ' ' && c != '\t') compact += c;
  }
  Term term{compact, {}};
  if (compact == "bias") return term;
  if (compact.empty()) bad_term(compact, "empty term name");
  std::string_view rest = compact;
  while (true) {
    const auto star = rest.find('*');
    term.factors.push_back(parse_factor(compact, rest.substr(0, star)));
    if (star == std::string_view::npos) break;
    rest.remove_prefix(star + 1);
  }
  return term;
}

RegressorMatrix build_regressors(const std::vector<flight_data::Maneuver>& maneuvers,
                                 const std::vector<std::string>& terms,
                                 const PoolOptions& options) {
  std::vector<Term> parsed;
  for (const auto& t : terms) {
    parsed.push_back(parse_term(t));
    for (std::size_t i = 0; i + 1 < parsed.size(); ++i) {
      if (parsed[i].name == parsed.back().name) bad_term(t, "term listed twice");
    }
  }
  RegressorMatrix out;
  Eigen::Index total = 0;
  for (const auto& m : maneuvers) {
    out.segments.push_back(static_cast<Eigen::Index>(m.samples()));
    total += out.segments.back();
  }
  for (const auto& t : parsed) out.names.push_back(t.name);
  out.columns.resize(total, static_cast<Eigen::Index>(parsed.size()));
  Eigen::Index row = 0;
  for (const auto& m : maneuvers) {
    const auto n = static_cast<Eigen::Index>(m.samples());
    for (std::size_t c = 0; c < parsed.size(); ++c) {
      out.columns.block(row, static_cast<Eigen::Index>(c), n, 1) =
          term_column(m, parsed[c], options);
    }
    row += n;
  }
  return out;
}

Eigen::VectorXd stack_response(const std::vector<flight_data::Maneuver>& maneuvers,
                               std::string_view name) {
  Eigen::Index total = 0;
  for (const auto& m : maneuvers) total += static_cast<Eigen::Index>(m.samples());
  Eigen::VectorXd z(total);
  Eigen::Index row = 0;
  for (const auto& m : maneuvers) {
    const auto n = static_cast<Eigen::Index>(m.samples());
    z.segment(row, n) = channel(m, name);
    row += n;
  }
  return z;
}

}  // namespace tailsim::estimation
