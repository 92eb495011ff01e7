#pragma once
/// Named regressors for equation-error estimation, built from maneuver records (Klein &
/// Morelli, Aircraft System Identification, 2006, §5.4: polynomial and spline candidates).
/// Term names (docs/cli-contract.md):
///   bias                               1
///   alpha beta phat qhat rhat          flow angles (rad) and non-dimensional rates
///   elevator aileron rudder flap       control deflections (rad); flap is channel te_flap,
///                                      else the maneuver's configured flap (a constant)
///   alpha^2                            integer powers 2..9 of one variable
///   alpha*beta                         products of any factors
///   (alpha-5deg)+  (alpha+2deg)+       linear spline max(alpha − k, 0), knot k = 5°, −2°
///                                      (no "deg": the knot is in SI, rad)
/// Non-dimensional rates: phat = p b/2V, qhat = q c̄/2V, rhat = r b/2V, taken from the
/// record's phat/qhat/rhat channels when present (the NASA files carry SIDPAC's), else
/// computed from p, q, r, V and the reference geometry (the options' override, else the
/// maneuver's metadata). Several maneuvers are stacked in order; each is one segment of
/// the RegressorMatrix, so the coloured-residual correction does not correlate across them.

#include "estimation/least_squares.h"
#include "flight_data/maneuver.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tailsim::estimation {

/// One factor of a term: variable^power, or the spline (variable − knot)+ when knot is set.
struct TermFactor {
  std::string variable;  ///< alpha, beta, phat, ..., flap
  int power = 1;
  std::optional<double> knot;  ///< rad (SI)
};

struct Term {
  std::string name;                 ///< the text it was parsed from, without blanks
  std::vector<TermFactor> factors;  ///< empty for the bias
};

/// Parses a term name as listed above. Throws InputError (channel = the term) naming the
/// accepted forms.
Term parse_term(std::string_view text);

struct PoolOptions {
  /// Span and chord for computing phat, qhat, rhat when a record has no such channel.
  std::optional<flight_data::ReferenceGeometry> geometry;
};

/// Columns of `terms` over `maneuvers` (stacked; segments = their sample counts).
/// Throws InputError naming the maneuver's file and the missing channel or geometry.
RegressorMatrix build_regressors(const std::vector<flight_data::Maneuver>& maneuvers,
                                 const std::vector<std::string>& terms,
                                 const PoolOptions& options = {});

/// The response channel (CX, CY, CZ, Cl, Cm, Cn or any other) stacked over `maneuvers`.
Eigen::VectorXd stack_response(const std::vector<flight_data::Maneuver>& maneuvers,
                               std::string_view channel);

}  // namespace tailsim::estimation
