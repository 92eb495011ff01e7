#include "database_builder/build_envelope.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace tailsim::database_builder {
namespace {

// The rules of database_build.h past the data (docs/database-build.md "Method").
constexpr std::string_view kLiftExtension = "lift_extension";
constexpr std::string_view kCmEdgeSlope = "cm_edge_slope";
constexpr std::string_view kHoldNearest = "hold_nearest";
constexpr std::string_view kHighestTestedFlap = "highest_tested_flap";
constexpr std::string_view kIcedEtaFactor = "iced_eta_factor";
constexpr std::string_view kSpeedIndependent = "speed_independent";

struct AlphaRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
};

// The fitted alpha ranges' intersection over the configurations (all CTs, or the lowest).
AlphaRange fitted_alpha(const EstimatedTotals& totals, bool lowest_ct_only) {
  const double lowest = thrust_coefficients(totals).front();
  AlphaRange r;
  for (const TotalsConfiguration& c : totals.configurations) {
    if (lowest_ct_only && c.thrust_coefficient != lowest) continue;
    r.lo = std::max(r.lo, c.alpha_min);
    r.hi = std::min(r.hi, c.alpha_max);
  }
  return r;
}

const std::vector<double>& breakpoints(const GriddedTable& t, std::size_t axis) {
  return t.grid().axis(axis).breakpoints;
}

class Builder {
 public:
  explicit Builder(const BuildInputs& in)
      : in_(in),
        reference_(in.totals.source.starts_with("reference") ||
                   in.totals.source.starts_with("Reference")),
        word_(reference_ ? kStatusReference : kStatusEstimated),
        flaps_(flap_settings(in.totals)),
        cts_(thrust_coefficients(in.totals)) {
    source_ = std::string(reference_ ? "reference model: " : "flight-test estimates: ")
                  .append(in.totals.source);
  }

  // A table over (alpha, flap[, thrust_coefficient]) built from the totals.
  TableEnvelope totals_table(const GriddedTable& t, bool lowest_ct_only,
                             std::string_view alpha_rule,
                             std::initializer_list<const char*> flight_variables) const {
    const AlphaRange a = fitted_alpha(in_.totals, lowest_ct_only);
    TableEnvelope e{source_, {}, {}};
    e.covered.push_back({"alpha", "rad", a.lo, a.hi});
    e.covered.push_back({"flap", "rad", flaps_.front(), flaps_.back()});
    e.status.push_back(
        range_statuses(breakpoints(t, 0), a.lo, a.hi, word_, alpha_rule, alpha_rule));
    e.status.push_back(flap_statuses(breakpoints(t, 1)));
    if (t.grid().rank() > 2) {
      e.covered.push_back({"thrust_coefficient", "1", cts_.front(), cts_.back()});
      e.status.push_back(value_statuses(breakpoints(t, 2), cts_, word_, "", kHoldNearest));
    }
    add_flight(e, flight_variables);
    return e;
  }

  TableEnvelope downwash(const GriddedTable& t) const {
    TableEnvelope e = totals_table(t, true, kLiftExtension, {});
    e.source = "DATCOM downwash from the wing lift of the " + source_;
    // Speed-independent by construction (database_build.h step 3): inside the flown speeds
    // the one breakpoint stands for them all.
    if (const CoveredRange* v = flight("airspeed")) {
      e.covered.push_back(*v);
      e.status.push_back(range_statuses(breakpoints(t, 3), v->min, v->max, word_, kSpeedIndependent,
                                        kSpeedIndependent));
    } else {
      e.status.emplace_back(breakpoints(t, 3).size(), std::string(word_));
    }
    return e;
  }

  TableEnvelope eta(const GriddedTable& t, IceState ice) const {
    TableEnvelope e{source_ + ", Cmde matching", {}, {}};
    e.covered.push_back({"flap", "rad", flaps_.front(), flaps_.back()});
    e.covered.push_back({"thrust_coefficient", "1", cts_.front(), cts_.back()});
    e.status.push_back(flap_statuses(breakpoints(t, 0)));
    e.status.push_back(value_statuses(breakpoints(t, 1), cts_, word_, "", kHoldNearest));
    if (ice == IceState::iced) {
      // No iced-tail flight data: iced_eta_factor x clean everywhere.
      e.source += ", iced = iced_eta_factor x clean";
      for (auto& axis : e.status) std::fill(axis.begin(), axis.end(), extrapolated(kIcedEtaFactor));
    }
    return e;
  }

  static TableEnvelope tail(const GriddedTable& t, const SectionCoverage& c) {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < c.elevator.size(); ++k) {
      lo = std::max(lo, c.alpha_min[k]);
      hi = std::min(hi, c.alpha_max[k]);
    }
    TableEnvelope e{c.source, {}, {}};
    if (lo <= hi) e.covered.push_back({"alpha_tail", "rad", lo, hi});
    e.covered.push_back({"elevator", "rad", c.elevator.front(), c.elevator.back()});
    e.status.push_back(
        range_statuses(breakpoints(t, 0), lo, hi, kStatusEstimated, kHoldNearest, kHoldNearest));
    e.status.push_back(
        value_statuses(breakpoints(t, 1), c.elevator, kStatusEstimated, "", kHoldNearest));
    return e;
  }

 private:
  // The builder fills a flap without flight data from the highest tested one, between
  // tested flaps too (database_build.h step 2).
  std::vector<std::string> flap_statuses(const std::vector<double>& b) const {
    return value_statuses(b, flaps_, word_, kHighestTestedFlap, kHighestTestedFlap);
  }
  const CoveredRange* flight(std::string_view variable) const {
    for (const CoveredRange& r : in_.coverage.flight)
      if (r.variable == variable) return &r;
    return nullptr;
  }
  void add_flight(TableEnvelope& e, std::initializer_list<const char*> variables) const {
    for (const char* v : variables)
      if (const CoveredRange* r = flight(v)) e.covered.push_back(*r);
  }

  const BuildInputs& in_;
  bool reference_;
  std::string_view word_;
  std::vector<double> flaps_, cts_;
  std::string source_;
};

}  // namespace

DatabaseEnvelope build_envelope(const BuildInputs& in, const AeroDatabase& db) {
  const Builder b(in);
  DatabaseEnvelope out;
  const WingBodyTables& wb = db.wing_body();
  out.emplace_back("/wing_body/CX_wb", b.totals_table(wb.cx, false, kLiftExtension, {"airspeed"}));
  out.emplace_back("/wing_body/CZ_wb", b.totals_table(wb.cz, false, kLiftExtension, {"airspeed"}));
  out.emplace_back("/wing_body/Cm_wb", b.totals_table(wb.cm, false, kCmEdgeSlope, {"airspeed"}));
  out.emplace_back("/wing_body/CZq_wb",
                   b.totals_table(wb.cz_q, true, kHoldNearest, {"airspeed", "qhat"}));
  out.emplace_back("/wing_body/Cmq_wb",
                   b.totals_table(wb.cm_q, true, kHoldNearest, {"airspeed", "qhat"}));
  out.emplace_back("/wing_body/Cm0_trim_bias",
                   b.totals_table(wb.cm0_trim_bias, false, kHoldNearest, {"airspeed"}));
  for (const IceState ice : {IceState::clean, IceState::iced}) {
    const ::tailsim::TailTables& t = db.tail(ice);
    const std::optional<SectionCoverage>& c =
        ice == IceState::clean ? in.coverage.tail_clean : in.coverage.tail_iced;
    const std::string group = ice == IceState::clean ? "/tail/clean/" : "/tail/iced/";
    if (c)
      for (const GriddedTable* table : {&t.lift, &t.drag, &t.pitching_moment, &t.hinge_moment})
        out.emplace_back(group + table->name(), Builder::tail(*table, *c));
    out.emplace_back("/eta_t/" + t.eta.name(), b.eta(t.eta, ice));
  }
  out.emplace_back("/downwash/epsilon", b.downwash(db.downwash().epsilon));
  out.emplace_back("/downwash/depsilon_dalpha", b.downwash(db.downwash().depsilon_dalpha));
  for (const auto& [path, table] : database_tables(db))
    if (path.starts_with("/lateral/"))
      out.emplace_back(
          path, b.totals_table(*table, true, kHoldNearest, {"airspeed", "beta", "phat", "rhat"}));
  return out;
}

}  // namespace tailsim::database_builder
