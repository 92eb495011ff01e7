#include "synthetic/linear_reference_totals.h"

#include <utility>

#include "core/units.h"

namespace tailsim::synthetic {

database_builder::EstimatedTotals linear_reference_totals(const LinearTotalsModel& m) {
  using namespace database_builder;
  using units::kDegree;
  const auto est = [](double v) { return Estimate{v, 0.0}; };
  EstimatedTotals t;
  t.source = m.source;
  for (const double flap_deg : m.flaps_deg)
    for (const double ct : m.thrust_coefficients) {
      TotalsConfiguration c;
      c.flap = flap_deg * kDegree;
      c.thrust_coefficient = ct;
      c.alpha_min = -2.0 * kDegree;
      c.alpha_max = 12.0 * kDegree;
      const bool flaps = flap_deg != m.flaps_deg.front();
      const double dcz = (flaps ? m.flap_cz : 0.0) + m.thrust_cz * ct;
      const double dcm = flaps ? m.flap_cm : 0.0;
      const double dcx = flaps ? m.flap_cx : 0.0;
      for (int d = -2; d <= 12; d += 2) {
        const double a = d * kDegree;
        TotalsAtAlpha p;
        p.alpha = a;
        p.elevator = -(m.cm0 + dcm + m.cma * a) / m.cmde;
        p.cx = est(m.cx0 + dcx + m.cxa * a + m.cxa2 * a * a);
        p.cz = est(m.cz0 + dcz + m.cza * a + m.czde * p.elevator);
        p.cm = est(m.cm0 + dcm + m.cma * a + m.cmde * p.elevator);
        p.cz_q = est(m.czq);
        p.cm_q = est(m.cmq);
        p.cz_elevator = est(m.czde);
        p.cm_elevator = est(m.cmde);
        p.lateral = m.lateral;
        c.points.push_back(p);
      }
      t.configurations.push_back(std::move(c));
    }
  return t;
}

}  // namespace tailsim::synthetic
