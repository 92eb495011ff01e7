#include "database_builder/database_build.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/elevator_increment.h"
#include "core/input_error.h"
#include "database_builder/build_envelope.h"
#include "database_builder/downwash_gradient.h"
#include "database_builder/lift_extension.h"
#include "database_builder/tail_share.h"
#include "database_builder/tail_tables_from_sections.h"

namespace tailsim::database_builder {
namespace {

using units::kDegree;

// The totals of one configuration on the database alpha grid, plus what the separation
// needs: the reference elevator and whether the point is a fitted breakpoint.
struct ConfigTotals {
  std::vector<double> cx, cz, cm, cz_q, cm_q, elevator;
  std::vector<LateralEstimates> lateral;
  std::vector<bool> fitted;
  std::optional<ExtendedLift> lift;
  std::vector<double> attached_lift, lift_values;  // at the grid
};

bool inside(const TotalsConfiguration& c, double a) { return a >= c.alpha_min && a <= c.alpha_max; }

std::vector<double> alpha_grid(const EstimatedTotals& totals, const BuildOptions& o) {
  double lo = totals.configurations.front().alpha_min, hi = totals.configurations.front().alpha_max;
  for (const auto& c : totals.configurations) {
    lo = std::min(lo, c.alpha_min);
    hi = std::max(hi, c.alpha_max);
  }
  std::vector<double> g;
  for (const auto& p : totals.configurations.front().points)
    if (p.alpha >= lo && p.alpha <= hi) g.push_back(p.alpha);
  const long n = std::lround(o.alpha_extent / o.alpha_step);
  for (long i = -n; i <= n; ++i) {
    const double a = static_cast<double>(i) * o.alpha_step;
    // Keep grid points clear of the fitted range (a breakpoint there comes from the totals).
    if (a < lo - 0.25 * o.alpha_step || a > hi + 0.25 * o.alpha_step) g.push_back(a);
  }
  std::sort(g.begin(), g.end());
  return g;
}

const FlapOption& flap_option(const BuildOptions& o, double flap) {
  for (const auto& f : o.flaps)
    if (std::abs(f.flap - flap) < 1e-9) return f;
  throw InputError({.channel = "flaps"},
                   fmt::format("no CLmax given for flap {:g} deg", flap / kDegree),
                   "list every flap setting with its cl_max in the build options");
}

double lift_of(double cx, double cz, double a) { return -cz * std::cos(a) + cx * std::sin(a); }
double drag_of(double cx, double cz, double a) { return -cx * std::cos(a) - cz * std::sin(a); }

// Totals of a tested configuration on the grid.
ConfigTotals tested_totals(const TotalsConfiguration& c, const std::vector<double>& grid,
                           double cl_max, double stall_rounding_max, const DragPolar& polar,
                           bool cx_includes_thrust) {
  std::vector<const TotalsAtAlpha*> in;
  for (const auto& p : c.points)
    if (inside(c, p.alpha)) in.push_back(&p);
  const double thrust = cx_includes_thrust ? c.thrust_coefficient : 0.0;
  std::vector<double> a_in, cl_in, cd_in;
  for (const auto* p : in) {
    a_in.push_back(p->alpha);
    cl_in.push_back(lift_of(p->cx.value - thrust, p->cz.value, p->alpha));
    cd_in.push_back(drag_of(p->cx.value - thrust, p->cz.value, p->alpha));
  }
  ConfigTotals t;
  t.lift.emplace(a_in, cl_in, cl_max, stall_rounding_max);
  const auto& lift = *t.lift;
  const auto edge_offset = [&](std::size_t k) {
    return cd_in[k] -
           (polar(lift.attached(a_in[k])) + thrust_drag_increment(c.thrust_coefficient, cl_in[k]));
  };
  const double offset_lo = edge_offset(0), offset_hi = edge_offset(a_in.size() - 1);
  const std::size_t last = in.size() - 1;
  // Cm is continued at the edge's reference elevator, held: with the edge's slope at a
  // constant elevator, dCm/dalpha along the reference elevator less Cm_de d(de_ref)/dalpha
  // (the totals are at de_ref(alpha); trimmed totals have Cm = 0 along it, and their slope
  // along it says nothing of the static stability).
  const auto constant_elevator_slope = [&](std::size_t i, std::size_t j, std::size_t edge) {
    const double da = a_in[j] - a_in[i];
    return (in[j]->cm.value - in[i]->cm.value) / da -
           in[edge]->cm_elevator.value * (in[j]->elevator - in[i]->elevator) / da;
  };
  const double cm_slope_lo = constant_elevator_slope(0, 1, 0);
  const double cm_slope_hi = constant_elevator_slope(last - 1, last, last);
  for (const double a : grid) {
    t.attached_lift.push_back(lift.attached(a));
    const auto bp =
        std::find_if(in.begin(), in.end(), [a](const auto* p) { return p->alpha == a; });
    if (bp != in.end()) {
      const TotalsAtAlpha& p = **bp;
      t.cx.push_back(p.cx.value - thrust);
      t.cz.push_back(p.cz.value);
      t.cm.push_back(p.cm.value);
      t.cz_q.push_back(p.cz_q.value);
      t.cm_q.push_back(p.cm_q.value);
      t.elevator.push_back(p.elevator);
      t.lateral.push_back(p.lateral);
      t.fitted.push_back(true);
      t.lift_values.push_back(lift_of(t.cx.back(), p.cz.value, a));
      continue;
    }
    if (a > c.alpha_min && a < c.alpha_max)
      throw InputError({.channel = "estimated_totals"},
                       fmt::format("alpha {:g} deg lies inside the fitted range of flap {:g} deg, "
                                   "CT {:g} but is not one of its breakpoints",
                                   a / kDegree, c.flap / kDegree, c.thrust_coefficient),
                       "give every configuration the same fitted breakpoints");
    const bool below = a < c.alpha_min;
    const TotalsAtAlpha& edge = below ? *in.front() : *in.back();
    const double cl = lift(a);
    const double cd = polar(lift.attached(a)) + thrust_drag_increment(c.thrust_coefficient, cl) +
                      (below ? offset_lo : offset_hi);
    t.cx.push_back(cl * std::sin(a) - cd * std::cos(a));
    t.cz.push_back(-cl * std::cos(a) - cd * std::sin(a));
    t.cm.push_back(edge.cm.value + (below ? cm_slope_lo : cm_slope_hi) * (a - edge.alpha));
    t.cz_q.push_back(edge.cz_q.value);
    t.cm_q.push_back(edge.cm_q.value);
    t.elevator.push_back(edge.elevator);
    t.lateral.push_back(edge.lateral);
    t.fitted.push_back(false);
    t.lift_values.push_back(cl);
  }
  return t;
}

// A flap setting without flight data, from the highest tested one (and the one below it
// for Cm, when there is one).
ConfigTotals extra_totals(const ConfigTotals& top, const ConfigTotals* below, double flap,
                          double top_flap, double below_flap, const FlapOption& option,
                          const DragPolar& polar, double ct, const std::vector<double>& grid) {
  ConfigTotals t = top;
  t.lift.emplace(top.lift->shifted(option.cl_max - top.lift->cl_max()));
  t.attached_lift.clear();
  t.lift_values.clear();
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const double a = grid[i];
    const double cl_top = top.lift_values[i];
    const double cd_top = drag_of(top.cx[i], top.cz[i], a);
    const double cl = (*t.lift)(a), att = t.lift->attached(a);
    const double cd = cd_top + option.cd_min_increment + polar(att) - polar(top.attached_lift[i]) +
                      thrust_drag_increment(ct, cl) - thrust_drag_increment(ct, cl_top);
    t.cx[i] = cl * std::sin(a) - cd * std::cos(a);
    t.cz[i] = -cl * std::cos(a) - cd * std::sin(a);
    if (below)
      t.cm[i] =
          top.cm[i] + (flap - top_flap) / (top_flap - below_flap) * (top.cm[i] - below->cm[i]);
    t.fitted[i] = false;
    t.attached_lift.push_back(att);
    t.lift_values.push_back(cl);
  }
  return t;
}

Axis clamp_axis(const char* name, const char* unit, std::vector<double> b) {
  return Axis{name, unit, std::move(b), OutOfRange::clamp};
}

// The database's breakpoints and every configuration's totals on them: what each step of
// the build shares.
struct BuildGrid {
  std::vector<double> alpha;         // the database alpha grid
  std::vector<double> tested_flaps;  // flaps with flight data, ascending
  std::vector<double> flaps;         // those and the options' extra ones above them
  std::vector<double> cts;           // thrust coefficients, ascending
  std::size_t top_index = 0;         // flaps[] index of the highest tested flap

  bool tested(double flap) const {
    return std::find(tested_flaps.begin(), tested_flaps.end(), flap) != tested_flaps.end();
  }
};

using TotalsByConfiguration = std::vector<std::vector<ConfigTotals>>;  // [flap][ct]

// The database's flaps (the tested ones and any extra ones of the options, which must lie
// above them) and alpha grid.
BuildGrid build_grid(const EstimatedTotals& totals, const BuildOptions& o) {
  BuildGrid g;
  g.tested_flaps = flap_settings(totals);
  g.cts = thrust_coefficients(totals);
  g.flaps = g.tested_flaps;
  for (const auto& f : o.flaps) {
    if (std::none_of(g.flaps.begin(), g.flaps.end(),
                     [&](double x) { return std::abs(x - f.flap) < 1e-9; })) {
      if (f.flap < g.tested_flaps.front())
        throw InputError(
            {.channel = "flaps"},
            fmt::format("flap {:g} deg is below the lowest tested flap", f.flap / kDegree),
            "extra flap settings must lie above the tested ones");
      g.flaps.push_back(f.flap);
    }
  }
  std::sort(g.flaps.begin(), g.flaps.end());
  g.alpha = alpha_grid(totals, o);
  g.top_index = static_cast<std::size_t>(
      std::find(g.flaps.begin(), g.flaps.end(), g.tested_flaps.back()) - g.flaps.begin());
  return g;
}

// Drag polar per tested flap, from its lowest-CT configuration.
std::map<double, DragPolar> drag_polars(const EstimatedTotals& totals, const BuildGrid& g,
                                        const BuildOptions& o) {
  std::map<double, DragPolar> polars;
  for (const double f : g.tested_flaps) {
    const TotalsConfiguration& c = *find_configuration(totals, f, g.cts.front());
    const double thrust = totals.cx_includes_thrust ? c.thrust_coefficient : 0.0;
    std::vector<double> cl, cd;
    for (const auto& p : c.points)
      if (inside(c, p.alpha)) {
        cl.push_back(lift_of(p.cx.value - thrust, p.cz.value, p.alpha));
        cd.push_back(drag_of(p.cx.value - thrust, p.cz.value, p.alpha));
      }
    polars.emplace(f, fit_drag_polar(cl, cd, o.drag_cl_min));
  }
  return polars;
}

// Step 2: the totals of every configuration on the grid; a flap without flight data from
// the highest tested flap (and the one below it).
TotalsByConfiguration configuration_totals(const EstimatedTotals& totals, const BuildGrid& g,
                                           const BuildOptions& o,
                                           const std::map<double, DragPolar>& polars) {
  TotalsByConfiguration t(g.flaps.size());
  const double top_flap = g.tested_flaps.back();
  const std::size_t top = g.top_index;
  for (std::size_t j = 0; j < g.flaps.size(); ++j) {
    const bool tested = g.tested(g.flaps[j]);
    const FlapOption& option = flap_option(o, g.flaps[j]);
    for (std::size_t k = 0; k < g.cts.size(); ++k) {
      if (tested) {
        t[j].push_back(tested_totals(*find_configuration(totals, g.flaps[j], g.cts[k]), g.alpha,
                                     option.cl_max, o.stall_rounding_max, polars.at(g.flaps[j]),
                                     totals.cx_includes_thrust));
      } else {
        const ConfigTotals* below = top > 0 ? &t[top - 1][k] : nullptr;
        t[j].push_back(extra_totals(t[top][k], below, g.flaps[j], top_flap,
                                    top > 0 ? g.flaps[top - 1] : top_flap, option,
                                    polars.at(top_flap), g.cts[k], g.alpha));
      }
    }
  }
  return t;
}

// Step 3: DATCOM downwash from the wing's lift (lowest CT), inside +-16 deg, with the power
// term at the propeller thrust coefficient of each CT at the options' speed.
struct Downwash {
  std::vector<double> alpha;  // inside +-16 deg
  DownwashGrid grid;
  DownwashTables tables;
  double speed = 0.0;

  double epsilon(double a, double f, std::size_t k) const {
    return tables.epsilon(a, f, grid.thrust[k], speed);
  }
  double gradient(double a, double f, std::size_t k) const {
    return tables.gradient(a, f, grid.thrust[k], speed);
  }
};

Downwash wing_downwash(const BuildInputs& in, const BuildGrid& g, const TotalsByConfiguration& t,
                       const Axis& flap_axis) {
  const BuildOptions& o = in.options;
  std::vector<double> dw_alpha;
  for (const double a : g.alpha)
    if (std::abs(a) <= 16.0 * kDegree + 1e-12) dw_alpha.push_back(a);
  std::vector<double> wing_cl;
  for (const double a : dw_alpha) {
    const std::size_t i =
        static_cast<std::size_t>(std::find(g.alpha.begin(), g.alpha.end(), a) - g.alpha.begin());
    for (std::size_t j = 0; j < g.flaps.size(); ++j)
      wing_cl.push_back(t[j][0].lift_values[i] - o.body_normal_force_slope * a);
  }
  const GriddedTable wing_lift("wing_CL", "1", "aircraft CL minus fuselage and propeller CN",
                               {clamp_axis("alpha", "rad", dw_alpha), flap_axis}, wing_cl);
  const double v = o.downwash_speed;
  const double n = in.power.prop_speed, d = in.power.prop_diameter;
  DownwashGrid dw_grid{dw_alpha, {}, {v}};
  for (const double ct : g.cts)
    dw_grid.thrust.push_back(ct * in.wing.area * v * v /
                             (2.0 * in.power.engines * n * n * std::pow(d, 4)));
  DownwashTables tables = build_downwash(wing_lift, in.downwash, in.power, dw_grid);
  // d eps/d alpha from the eps table itself (downwash_gradient.h), so the lag and the
  // steady downwash agree by construction; DATCOM's analytic gradient differs from the
  // interpolated table's slope by up to ~5 % (flaps 20, alpha 0..2 deg).
  tables.gradient = alpha_gradient(
      tables.epsilon, "depsilon_dalpha",
      "downwash gradient at the tail: d epsilon/d alpha of the epsilon table (its slope in "
      "each alpha cell, passing to the next within 1e-3 of a cell of each breakpoint)");
  return Downwash{std::move(dw_alpha), std::move(dw_grid), std::move(tables), v};
}

// Step 4: eta_t per configuration ([flap][ct]) from Cmde matching: the weighted mean of
// Cmde over the tail's Cmde at eta = 1 (a flap without flight data: the highest tested
// flap's). Adds each configuration's line to the report.
std::vector<double> match_eta(const BuildInputs& in, const BuildGrid& g,
                              const TotalsByConfiguration& t,
                              const ::tailsim::TailTables& clean_unit, const Downwash& dw,
                              BuildReport& report) {
  const std::size_t nf = g.flaps.size(), nc = g.cts.size();
  std::vector<double> eta(nf * nc);
  for (std::size_t j = 0; j < nf; ++j)
    for (std::size_t k = 0; k < nc; ++k) {
      const std::size_t jt = g.tested(g.flaps[j]) ? j : g.top_index;
      const TotalsConfiguration& c = *find_configuration(in.totals, g.flaps[jt], g.cts[k]);
      double sum = 0.0, weights = 0.0;
      bool all_sigma = true;
      for (const auto& p : c.points)
        if (inside(c, p.alpha) && !(p.cm_elevator.std_error > 0.0)) all_sigma = false;
      for (const auto& p : c.points) {
        if (!inside(c, p.alpha)) continue;
        const double flow = p.alpha - dw.epsilon(p.alpha, g.flaps[jt], k);
        const double per_unit =
            tail_share_elevator_slope(clean_unit, in.wing, in.tail, 1.0, flow, p.elevator).cm;
        const double w =
            all_sigma ? 1.0 / (p.cm_elevator.std_error * p.cm_elevator.std_error) : 1.0;
        sum += w * p.cm_elevator.value / per_unit;
        weights += w;
      }
      eta[j * nc + k] = sum / weights;
      if (!(eta[j * nc + k] > 0.0) || !std::isfinite(eta[j * nc + k]))
        throw InputError({.channel = "eta_t"},
                         fmt::format("Cmde matching gives eta_t = {:g} at flap {:g} deg, CT {:g}",
                                     eta[j * nc + k], g.flaps[j] / kDegree, g.cts[k]),
                         "check the sign and size of the Cmde estimates and the tail tables");
      const ConfigTotals& ct = t[j][k];
      report.configurations.push_back({g.flaps[j], g.cts[k], jt == j, eta[j * nc + k],
                                       ct.lift->stall_alpha(), ct.lift->cl_max(),
                                       ct.lift->zero_lift_alpha()});
    }
  return eta;
}

// Step 4, per side: the factors of the clean tail's elevator increment, trailing edge up
// and down, that make eta_t times the tail's one-sided slope at zero deflection equal the
// totals' per-side Cm slope (database_build.h); 1, 1 without them.
std::pair<double, double> match_elevator_sides(const BuildInputs& in, const BuildGrid& g,
                                               const ::tailsim::TailTables& clean_unit,
                                               const Downwash& dw, const std::vector<double>& eta) {
  const double h = kTailElevatorStep;
  double up = 0.0, down = 0.0, w_up = 0.0, w_down = 0.0;
  const std::size_t nc = g.cts.size();
  // Weights 1/sigma^2 when every sigma is known, else equal (as eta_t's).
  bool all_sigma = true;
  for (const auto& c : in.totals.configurations)
    for (const auto& p : c.points)
      if (inside(c, p.alpha) && p.elevator_sides &&
          !(p.elevator_sides->cm_up.std_error > 0.0 && p.elevator_sides->cm_down.std_error > 0.0))
        all_sigma = false;
  const auto weight = [&](const Estimate& e) {
    return all_sigma ? 1.0 / (e.std_error * e.std_error) : 1.0;
  };
  for (std::size_t j = 0; j < g.flaps.size(); ++j) {
    if (!g.tested(g.flaps[j])) continue;
    for (std::size_t k = 0; k < nc; ++k) {
      const TotalsConfiguration& c = *find_configuration(in.totals, g.flaps[j], g.cts[k]);
      for (const auto& p : c.points) {
        if (!inside(c, p.alpha) || !p.elevator_sides) continue;
        const double flow = p.alpha - dw.epsilon(p.alpha, g.flaps[j], k);
        const auto share = [&](double de) {
          return tail_share(clean_unit, in.wing, in.tail, eta[j * nc + k], flow, de).cm;
        };
        const double s_up = (share(0.0) - share(-h)) / h, s_down = (share(h) - share(0.0)) / h;
        const ElevatorSides& e = *p.elevator_sides;
        up += weight(e.cm_up) * e.cm_up.value / s_up;
        w_up += weight(e.cm_up);
        down += weight(e.cm_down) * e.cm_down.value / s_down;
        w_down += weight(e.cm_down);
      }
    }
  }
  if (w_up == 0.0) return {1.0, 1.0};
  const std::pair<double, double> f{up / w_up, down / w_down};
  if (!(f.first > 0.0) || !(f.second > 0.0) || !std::isfinite(f.first) || !std::isfinite(f.second))
    throw InputError({.channel = "Cmde_up"},
                     fmt::format("matching the elevator per side gives factors {:g} (trailing "
                                 "edge up) and {:g} (down)",
                                 f.first, f.second),
                     "check the sign and size of the Cmde_up/Cmde_down estimates");
  return f;
}

// The database's table axes, and the tables of the wing-body and lateral groups on them.
struct DatabaseAxes {
  Axis alpha, flap, ct;
  std::string note;  // every wing-body and lateral table's description

  GriddedTable config_table(const char* name, std::vector<double> values) const {
    return GriddedTable(name, "1", note, {alpha, flap, ct}, std::move(values));
  }
  GriddedTable rate_table(const char* name, std::vector<double> values) const {
    return GriddedTable(name, "1/rad", note, {alpha, flap}, std::move(values));
  }
};

// Step 5: wing-body = totals - clean tail share; the rate derivatives less the tail's (with
// the lagged downwash) at the lowest CT; Cm0_trim_bias. Outside the fitted range, and for a
// flap without flight data, bias and rate derivatives as the edge's or the tested flap's.
WingBodyTables separate_wing_body(const BuildInputs& in, const BuildGrid& g,
                                  const TotalsByConfiguration& t, const std::vector<double>& eta,
                                  const ::tailsim::TailTables& clean_unit, const Downwash& dw,
                                  const DatabaseAxes& axes) {
  const std::size_t na = g.alpha.size(), nf = g.flaps.size(), nc = g.cts.size();
  const std::size_t top_index = g.top_index;
  std::vector<double> cx(na * nf * nc), cz(cx.size()), cm(cx.size()), bias(cx.size());
  std::vector<double> czq(na * nf), cmq(na * nf);
  const double arm_ratio = 2.0 * in.tail.arm / in.wing.chord;
  for (std::size_t j = 0; j < nf; ++j)
    for (std::size_t k = 0; k < nc; ++k) {
      const ConfigTotals& c = t[j][k];
      const double e = eta[j * nc + k];
      std::optional<std::size_t> first, last;
      for (std::size_t i = 0; i < na; ++i)
        if (c.fitted[i]) {
          if (!first) first = i;
          last = i;
        }
      for (std::size_t i = 0; i < na; ++i) {
        const double a = g.alpha[i];
        const double flow = a - dw.epsilon(a, g.flaps[j], k);
        const TailShare s = tail_share(clean_unit, in.wing, in.tail, e, flow, c.elevator[i]);
        const std::size_t idx = (i * nf + j) * nc + k;
        cx[idx] = c.cx[i] - s.cx;
        cz[idx] = c.cz[i] - s.cz;
        cm[idx] = c.cm[i] - s.cm;
        bias[idx] = c.fitted[i] ? -c.cm[i] : 0.0;
        if (k == 0) {
          const TailShare slope =
              tail_share_alpha_slope(clean_unit, in.wing, in.tail, e, flow, c.elevator[i]);
          // Per qhat, the tail's flow angle moves by 2 l_t/cbar through q and, with
          // alpha-dot = q, by 2 l_lag/cbar deps/dalpha through the lagged downwash: an
          // equation-error q derivative holds both (docs/database-build.md, step 6).
          const double per_qhat = arm_ratio + 2.0 * in.tail.downwash_lag_length / in.wing.chord *
                                                  dw.gradient(a, g.flaps[j], 0);
          czq[i * nf + j] = c.cz_q[i] - per_qhat * slope.cz;
          cmq[i * nf + j] = c.cm_q[i] - per_qhat * slope.cm;
        }
      }
      // Outside the fitted range: bias and rate derivatives held at the edge values.
      if (first) {
        for (std::size_t i = 0; i < na; ++i) {
          if (c.fitted[i]) continue;
          const std::size_t edge = i < *first ? *first : *last;
          bias[(i * nf + j) * nc + k] = bias[(edge * nf + j) * nc + k];
          if (k == 0) {
            czq[i * nf + j] = czq[edge * nf + j];
            cmq[i * nf + j] = cmq[edge * nf + j];
          }
        }
      } else {  // a flap without flight data: the tested flap's bias and rate tables
        for (std::size_t i = 0; i < na; ++i) {
          bias[(i * nf + j) * nc + k] = bias[(i * nf + top_index) * nc + k];
          if (k == 0) {
            czq[i * nf + j] = czq[i * nf + top_index];
            cmq[i * nf + j] = cmq[i * nf + top_index];
          }
        }
      }
    }
  return WingBodyTables{axes.config_table("CX_wb", cx), axes.config_table("CZ_wb", cz),
                        axes.config_table("Cm_wb", cm), axes.rate_table("CZq_wb", czq),
                        axes.rate_table("Cmq_wb", cmq), axes.config_table("Cm0_trim_bias", bias)};
}

// The downwash on the database's axes (speed-independent, see step 3).
::tailsim::DownwashTables database_downwash(const BuildGrid& g, const Downwash& dw,
                                            const DatabaseAxes& axes) {
  std::vector<double> eps;
  for (const double a : dw.alpha)
    for (std::size_t j = 0; j < g.flaps.size(); ++j)
      for (std::size_t k = 0; k < g.cts.size(); ++k) eps.push_back(dw.epsilon(a, g.flaps[j], k));
  const std::vector<Axis> dw_axes{clamp_axis("alpha", "rad", dw.alpha), axes.flap, axes.ct,
                                  clamp_axis("airspeed", "m/s", {dw.speed})};
  GriddedTable epsilon("epsilon", "rad", dw.tables.epsilon.description(), dw_axes, eps);
  // The gradient of this very table (downwash_gradient.h): consistent by construction.
  GriddedTable gradient =
      alpha_gradient(epsilon, "depsilon_dalpha", dw.tables.gradient.description());
  return ::tailsim::DownwashTables{std::move(epsilon), std::move(gradient)};
}

// Lateral: the totals of the lowest CT, held outside the fitted range.
LateralTables lateral_tables(const BuildGrid& g, const TotalsByConfiguration& t,
                             const DatabaseAxes& axes) {
  const auto lateral = [&](const char* name, Estimate LateralEstimates::*member) {
    std::vector<double> values;
    for (std::size_t i = 0; i < g.alpha.size(); ++i)
      for (std::size_t j = 0; j < g.flaps.size(); ++j)
        values.push_back((t[j][0].lateral[i].*member).value);
    return axes.rate_table(name, std::move(values));
  };
  using L = LateralEstimates;
  return LateralTables{lateral("CY_beta", &L::cy_beta),  lateral("CY_p", &L::cy_p),
                       lateral("CY_r", &L::cy_r),        lateral("CY_da", &L::cy_aileron),
                       lateral("CY_dr", &L::cy_rudder),  lateral("Cl_beta", &L::cl_beta),
                       lateral("Cl_p", &L::cl_p),        lateral("Cl_r", &L::cl_r),
                       lateral("Cl_da", &L::cl_aileron), lateral("Cl_dr", &L::cl_rudder),
                       lateral("Cn_beta", &L::cn_beta),  lateral("Cn_p", &L::cn_p),
                       lateral("Cn_r", &L::cn_r),        lateral("Cn_da", &L::cn_aileron),
                       lateral("Cn_dr", &L::cn_rudder)};
}

}  // namespace

BuildResult build_database(const BuildInputs& in) {
  const EstimatedTotals& totals = in.totals;
  validate(totals);
  if (in.power.engines < 1)
    throw InputError({.channel = "engines"},
                     fmt::format("the build takes {} engines", in.power.engines),
                     "give the aircraft's number of propellers (at least 1)");
  const BuildOptions& o = in.options;
  const BuildGrid g = build_grid(totals, o);
  const std::size_t nf = g.flaps.size(), nc = g.cts.size();

  // Step 2 (the steps of database_build.h): every configuration's totals on the grid.
  BuildReport report;
  report.alpha = g.alpha;
  const std::map<double, DragPolar> polars = drag_polars(totals, g, o);
  for (const double f : g.tested_flaps) report.polars.push_back(polars.at(f));
  const TotalsByConfiguration t = configuration_totals(totals, g, o, polars);

  // Step 1: the 3-D tail tables; the clean ones at eta_t = 1 for the tail's share.
  TailTables clean3d = correct_to_3d(in.section_clean, in.tail_clean);
  const TailTables iced3d = correct_to_3d(in.section_iced, in.tail_iced);
  const DatabaseAxes axes{
      clamp_axis("alpha", "rad", g.alpha), clamp_axis("flap", "rad", g.flaps),
      clamp_axis("thrust_coefficient", "1", g.cts),
      fmt::format("built from {} (database_builder/database_build.h)", totals.source)};
  const GriddedTable placeholder_eta("eta_t_clean", "1", "", {axes.flap, axes.ct},
                                     std::vector<double>(nf * nc, 1.0));
  ::tailsim::TailTables clean_unit = schema_tail_tables(clean3d, placeholder_eta);

  // Steps 3 and 4: downwash, then eta_t (clean; iced = iced_eta_factor x clean), the clean
  // tail's elevator matched per side where the totals say how.
  const Downwash dw = wing_downwash(in, g, t, axes.flap);
  const std::vector<double> eta = match_eta(in, g, t, clean_unit, dw, report);
  const auto [up, down] = match_elevator_sides(in, g, clean_unit, dw, eta);
  if (up != 1.0 || down != 1.0) {
    // Lift, drag and moment alike: the share's elevator increment scales with them.
    for (GriddedTable* table : {&clean3d.cl, &clean3d.cd, &clean3d.cm})
      *table = scaled_elevator_increment(
          scaled_elevator_increment(*table, ElevatorSide::trailing_edge_up, up),
          ElevatorSide::trailing_edge_down, down);
    clean_unit = schema_tail_tables(clean3d, placeholder_eta);
    report.elevator_up_factor = up;
    report.elevator_down_factor = down;
  }
  std::vector<double> eta_iced = eta;
  for (double& e : eta_iced) e *= o.iced_eta_factor;
  const std::string eta_note = "eta_t from Cmde matching (database_builder/database_build.h)";
  GriddedTable eta_clean_table("eta_t_clean", "1", eta_note, {axes.flap, axes.ct}, eta);
  GriddedTable eta_iced_table("eta_t_iced", "1",
                              eta_note + fmt::format(", iced = {:g} x clean", o.iced_eta_factor),
                              {axes.flap, axes.ct}, eta_iced);

  // Step 5 and the database's groups.
  WingBodyTables wb = separate_wing_body(in, g, t, eta, clean_unit, dw, axes);
  ::tailsim::DownwashTables downwash = database_downwash(g, dw, axes);
  LateralTables lat = lateral_tables(g, t, axes);
  AeroDatabase db(in.identity, in.wing, in.tail, std::move(wb),
                  schema_tail_tables(clean3d, std::move(eta_clean_table)),
                  schema_tail_tables(iced3d, std::move(eta_iced_table)), std::move(downwash),
                  std::move(lat), {}, in.mass_properties);
  // The same tables with what the data behind each covered (build_envelope.h).
  DatabaseEnvelope envelope = build_envelope(in, db);
  AeroDatabase with_envelope(db.identity(), db.wing(), db.tail_geometry(), db.wing_body(),
                             db.tail(IceState::clean), db.tail(IceState::iced), db.downwash(),
                             db.lateral(), std::move(envelope), db.mass_properties());
  return {std::move(with_envelope), std::move(report)};
}

}  // namespace tailsim::database_builder
