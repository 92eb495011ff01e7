#pragma once
/// The "totals" of a reference model that is linear in alpha (docs/database-build.md): per
/// flap and thrust coefficient, the points alpha = -2 .. 12 deg every 2 deg, each trimmed
/// (the elevator that zeroes Cm there, de = -(Cm0 + dCm + Cma alpha)/Cmde), with constant
/// flap increments and a slipstream lift dCZ per unit CT. Standard errors are zero (no
/// estimates). The reference Twin Otter and the SYNTHETIC trainer are two such models.

#include <string>
#include <vector>

#include "database_builder/estimated_totals.h"

namespace tailsim::synthetic {

struct LinearTotalsModel {
  std::string source;
  double cx0 = 0.0, cxa = 0.0, cxa2 = 0.0;  ///< per rad, per rad^2
  double cz0 = 0.0, cza = 0.0, czq = 0.0, czde = 0.0;
  double cm0 = 0.0, cma = 0.0, cmq = 0.0, cmde = 0.0;
  database_builder::LateralEstimates lateral;
  std::vector<double> flaps_deg;                       ///< the first one flaps up (no increments)
  std::vector<double> thrust_coefficients;             ///< 1
  double flap_cx = 0.0, flap_cz = 0.0, flap_cm = 0.0;  ///< added at every flap but the first
  double thrust_cz = 0.0;                              ///< dCZ per unit CT (slipstream lift)
};

database_builder::EstimatedTotals linear_reference_totals(const LinearTotalsModel& m);

}  // namespace tailsim::synthetic
