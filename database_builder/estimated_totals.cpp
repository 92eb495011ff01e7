#include "database_builder/estimated_totals.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/input_error.h"
#include "core/units.h"

namespace tailsim::database_builder {
namespace {

std::vector<double> distinct(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

[[noreturn]] void fail(const TotalsConfiguration& c, const std::string& problem) {
  throw InputError({.channel = "estimated_totals"},
                   fmt::format("configuration flap {:g} deg, CT {:g}: {}", c.flap / units::kDegree,
                               c.thrust_coefficient, problem),
                   "fix the estimated totals");
}

void check(const TotalsConfiguration& c, const Estimate& e, const char* name, double alpha) {
  if (!std::isfinite(e.value) || !std::isfinite(e.std_error) || e.std_error < 0.0)
    fail(c, fmt::format("{} at alpha {:g} deg is not finite or has a negative standard error", name,
                        alpha / units::kDegree));
}

}  // namespace

std::vector<double> flap_settings(const EstimatedTotals& totals) {
  std::vector<double> v;
  for (const auto& c : totals.configurations) v.push_back(c.flap);
  return distinct(std::move(v));
}

std::vector<double> thrust_coefficients(const EstimatedTotals& totals) {
  std::vector<double> v;
  for (const auto& c : totals.configurations) v.push_back(c.thrust_coefficient);
  return distinct(std::move(v));
}

const TotalsConfiguration* find_configuration(const EstimatedTotals& totals, double flap,
                                              double thrust_coefficient) {
  for (const auto& c : totals.configurations)
    if (c.flap == flap && c.thrust_coefficient == thrust_coefficient) return &c;
  return nullptr;
}

void validate(const EstimatedTotals& totals) {
  if (totals.configurations.empty())
    throw InputError({.channel = "estimated_totals"}, "no configurations",
                     "give at least one (flap, CT) configuration");
  const auto flaps = flap_settings(totals);
  const auto cts = thrust_coefficients(totals);
  if (totals.configurations.size() != flaps.size() * cts.size())
    fail(totals.configurations.front(),
         fmt::format("{} configurations do not make a complete grid of {} flaps x {} CT",
                     totals.configurations.size(), flaps.size(), cts.size()));
  const auto& first = totals.configurations.front();
  for (const auto& c : totals.configurations) {
    if (!std::isfinite(c.flap) || !std::isfinite(c.thrust_coefficient))
      fail(c, "flap or CT not finite");
    if (c.points.size() != first.points.size()) fail(c, "alpha breakpoints differ");
    for (std::size_t i = 0; i < c.points.size(); ++i) {
      const TotalsAtAlpha& p = c.points[i];
      if (p.alpha != first.points[i].alpha) fail(c, "alpha breakpoints differ");
      if (!std::isfinite(p.alpha) || !std::isfinite(p.elevator))
        fail(c, "alpha or elevator not finite");
      if (i > 0 && !(p.alpha > c.points[i - 1].alpha)) fail(c, "alpha does not increase");
      for (const auto& [e, name] : {std::pair{&p.cx, "CX"},
                                    {&p.cz, "CZ"},
                                    {&p.cm, "Cm"},
                                    {&p.cz_q, "CZq"},
                                    {&p.cm_q, "Cmq"},
                                    {&p.cz_elevator, "CZde"},
                                    {&p.cm_elevator, "Cmde"}})
        check(c, *e, name, p.alpha);
      if (p.elevator_sides) {
        check(c, p.elevator_sides->cm_up, "Cmde_up", p.alpha);
        check(c, p.elevator_sides->cm_down, "Cmde_down", p.alpha);
      }
      if (p.elevator_sides.has_value() != c.points.front().elevator_sides.has_value())
        fail(c, "some points give the elevator slopes per side and some do not");
      const LateralEstimates& l = p.lateral;
      for (const Estimate* e :
           {&l.cy_beta, &l.cy_p, &l.cy_r, &l.cy_aileron, &l.cy_rudder, &l.cl_beta, &l.cl_p, &l.cl_r,
            &l.cl_aileron, &l.cl_rudder, &l.cn_beta, &l.cn_p, &l.cn_r, &l.cn_aileron, &l.cn_rudder})
        check(c, *e, "a lateral derivative", p.alpha);
    }
    if (!(c.alpha_max > c.alpha_min)) fail(c, "empty fitted alpha range");
    const auto inside = std::count_if(c.points.begin(), c.points.end(), [&](const auto& p) {
      return p.alpha >= c.alpha_min && p.alpha <= c.alpha_max;
    });
    if (inside < 2) fail(c, "fewer than two breakpoints inside the fitted alpha range");
  }
}

}  // namespace tailsim::database_builder
