#pragma once
/// The uncertainty of a database for Monte Carlo risk (docs/risk.md): a fixed list of
/// uncertain inputs, each a smooth change of whole tables (never per-breakpoint noise, so a
/// realisation keeps the tables' shapes: monotone axes, the same kinks, the same shared
/// grids), its spread and the correlations between them. What each input does:
///   cm_wb_offset            Cm_wb + x                              (1)
///   cm_wb_alpha_slope       Cm_wb + x alpha                        (1/rad)
///   cz_wb_scale             CZ_wb (1 + x)                          (1)
///   cmq_wb_scale            Cmq_wb (1 + x)                         (1)
///   downwash_scale          epsilon, depsilon_dalpha (1 + x)       (1)
///   tail_lift_scale         CL_t of both ice states (1 + x)        (1)
///   tail_hinge_scale        Ch_t of both ice states (1 + x)        (1)
///   tail_stall_shift_clean  the clean tail's stall angle + x: the alpha_t < 0 part of its
///                           four tables stretched linearly about alpha_t = 0 (rad)
///   tail_stall_shift_iced   the same for the iced tail (rad)
///   cg_shift                c.g. aft by x cbar: Cm_wb - x CZ_wb, tail arm - x cbar (1)
///   weight_scale            the battery's weight (1 + x)           (1)
/// Distributions: normal (spread = sigma) or uniform (spread = half-width), joined by a
/// Gaussian copula: standard normals z = L u (L L^T = the correlation matrix, u independent),
/// then x = sigma z or x = h (2 Phi(z) - 1). So the correlations are those of the z.

#include <array>
#include <cstddef>
#include <string_view>

#include "core/aero_database.h"

namespace tailsim::workflows {

enum class UncertainInput : std::size_t {
  cm_wb_offset,
  cm_wb_alpha_slope,
  cz_wb_scale,
  cmq_wb_scale,
  downwash_scale,
  tail_lift_scale,
  tail_hinge_scale,
  tail_stall_shift_clean,
  tail_stall_shift_iced,
  cg_shift,
  weight_scale,
};
inline constexpr std::size_t kUncertainInputs = 11;

std::string_view to_string(UncertainInput input);
/// The SI unit of the input's value ("1", "1/rad", "rad").
std::string_view unit_of(UncertainInput input);

enum class InputDistribution { normal, uniform };

struct InputSpread {
  InputDistribution distribution = InputDistribution::normal;
  double spread = 0.0;  ///< sigma (normal) or half-width (uniform), in the input's unit; >= 0
};

struct UncertaintyModel {
  std::array<InputSpread, kUncertainInputs> inputs{};
  /// Row-major, symmetric, unit diagonal, positive definite (checked by the Cholesky).
  std::array<double, kUncertainInputs * kUncertainInputs> correlation{};

  const InputSpread& operator[](UncertainInput i) const {
    return inputs[static_cast<std::size_t>(i)];
  }
  double correlation_of(UncertainInput a, UncertainInput b) const {
    return correlation[static_cast<std::size_t>(a) * kUncertainInputs +
                       static_cast<std::size_t>(b)];
  }
};

/// The documented default (docs/risk.md "Default model"): used for `reference` and for any
/// database that records no uncertainty of its own. Assumed numbers, not estimates.
UncertaintyModel default_uncertainty_model();

/// Every spread times `factor` (>= 0; 0: no uncertainty, every realisation the nominal).
UncertaintyModel scaled(const UncertaintyModel& model, double factor);

/// The lower-triangular Cholesky factor of the correlation (row-major). InputError when
/// the matrix is not symmetric with a unit diagonal or not positive definite.
std::array<double, kUncertainInputs * kUncertainInputs> correlation_factor(
    const UncertaintyModel& model);

}  // namespace tailsim::workflows
