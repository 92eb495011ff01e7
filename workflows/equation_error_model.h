#pragma once
/// Equation-error models for `tailsim estimate --method ls|swr` (docs/estimation.md): an
/// equation per response coefficient with its least-squares regressors and, for stepwise
/// regression, the extra candidates. The built-in `lat` and `lon` models are SIDPAC's
/// regressor sets (cli-contract.md) with an extended stepwise pool; a model file (TOML,
/// read strictly) names its own. Fits of a model to maneuvers and predictions with it.

#include <optional>
#include <string>
#include <vector>

#include "estimation/least_squares.h"
#include "estimation/stepwise_regression.h"
#include "flight_data/maneuver.h"

namespace tailsim::workflows {

/// One equation of a model: its response channel, the least-squares regressors, and for
/// stepwise the extra candidates (the pool is terms + candidates + the α splines).
struct Equation {
  std::string channel;
  std::vector<std::string> terms;
  std::vector<std::string> candidates;
};

struct Model {
  std::vector<Equation> equations;
  estimation::StepwiseOptions swr;
  std::vector<double> knots_deg;  ///< α spline knots added to every stepwise pool
};

Model builtin_lateral();
Model builtin_longitudinal();
/// A model file (TOML). InputError naming the file, line and key for a bad one: an unknown
/// key, a term that does not parse or is listed twice, a threshold or knot outside its
/// allowed range (docs/estimation.md).
Model read_model_file(const std::string& file);
/// "lat", "lon" or the path of a model file.
Model model_for(const std::string& name);

/// InputError naming the maneuver's file when one of `maneuvers` lacks `channel`.
void require_channel(const std::vector<flight_data::Maneuver>& maneuvers,
                     const std::string& channel);

/// The stepwise pool of `e`: its terms, its candidates and an α spline per knot, bias last.
std::vector<std::string> stepwise_pool(const Equation& e, const std::vector<double>& knots_deg);

struct EquationResult {
  std::string channel;
  estimation::LeastSquaresFit fit;
  double pse = 0.0;  ///< predicted squared error (the stepwise criterion, also for ls)
  std::optional<estimation::StepwiseResult> stepwise;
};

/// Fits equation `e` of `model` by "ls" (the equation's terms) or "swr" (stepwise over its
/// pool). A fit that is not ok is an error naming the equation and the reason.
EquationResult estimate_equation(const Equation& e, const Model& model, const std::string& method,
                                 const std::vector<flight_data::Maneuver>& maneuvers);

struct Prediction {
  double r2, theil_u, rms;
};

/// The fitted equation's prediction of `maneuvers`: R², Theil's U and the rms residual.
Prediction predict(const EquationResult& r, const std::vector<flight_data::Maneuver>& maneuvers);

}  // namespace tailsim::workflows
