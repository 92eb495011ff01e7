#include "workflows/uncertainty_model.h"

#include <cmath>
#include <string>

#include "core/input_error.h"

namespace tailsim::workflows {
namespace {

constexpr double kDeg = 0.017453292519943295;

void set_correlation(UncertaintyModel& m, UncertainInput a, UncertainInput b, double r) {
  const auto i = static_cast<std::size_t>(a), j = static_cast<std::size_t>(b);
  m.correlation[i * kUncertainInputs + j] = r;
  m.correlation[j * kUncertainInputs + i] = r;
}

}  // namespace

std::string_view to_string(UncertainInput input) {
  switch (input) {
    case UncertainInput::cm_wb_offset: return "cm_wb_offset";
    case UncertainInput::cm_wb_alpha_slope: return "cm_wb_alpha_slope";
    case UncertainInput::cz_wb_scale: return "cz_wb_scale";
    case UncertainInput::cmq_wb_scale: return "cmq_wb_scale";
    case UncertainInput::downwash_scale: return "downwash_scale";
    case UncertainInput::tail_lift_scale: return "tail_lift_scale";
    case UncertainInput::tail_hinge_scale: return "tail_hinge_scale";
    case UncertainInput::tail_stall_shift_clean: return "tail_stall_shift_clean";
    case UncertainInput::tail_stall_shift_iced: return "tail_stall_shift_iced";
    case UncertainInput::cg_shift: return "cg_shift";
    case UncertainInput::weight_scale: return "weight_scale";
  }
  return "unknown";
}

std::string_view unit_of(UncertainInput input) {
  switch (input) {
    case UncertainInput::cm_wb_alpha_slope: return "1/rad";
    case UncertainInput::tail_stall_shift_clean:
    case UncertainInput::tail_stall_shift_iced: return "rad";
    default: return "1";
  }
}

UncertaintyModel default_uncertainty_model() {
  using enum UncertainInput;
  UncertaintyModel m;
  const auto set = [&m](UncertainInput i, InputDistribution d, double spread) {
    m.inputs[static_cast<std::size_t>(i)] = {d, spread};
  };
  using enum InputDistribution;
  set(cm_wb_offset, normal, 0.005);
  set(cm_wb_alpha_slope, normal, 0.03);
  set(cz_wb_scale, normal, 0.02);
  set(cmq_wb_scale, normal, 0.10);
  set(downwash_scale, normal, 0.10);
  set(tail_lift_scale, normal, 0.03);
  set(tail_hinge_scale, normal, 0.05);
  set(tail_stall_shift_clean, normal, 0.5 * kDeg);
  set(tail_stall_shift_iced, normal, 1.0 * kDeg);
  set(cg_shift, uniform, 0.05);
  set(weight_scale, uniform, 0.05);
  for (std::size_t i = 0; i < kUncertainInputs; ++i) m.correlation[i * kUncertainInputs + i] = 1.0;
  // An intercept and slope fitted over alpha > 0 are anti-correlated; the clean and iced
  // section data come from one model and one tunnel; a c.g. moved aft comes with weight
  // in the aft cabin.
  set_correlation(m, cm_wb_offset, cm_wb_alpha_slope, -0.6);
  set_correlation(m, tail_stall_shift_clean, tail_stall_shift_iced, 0.5);
  set_correlation(m, tail_lift_scale, tail_hinge_scale, 0.3);
  set_correlation(m, cg_shift, weight_scale, 0.3);
  return m;
}

UncertaintyModel scaled(const UncertaintyModel& model, double factor) {
  if (!(factor >= 0.0) || !std::isfinite(factor))
    throw InputError({.channel = "--uncertainty-scale"}, "the factor must be finite and >= 0",
                     "give e.g. --uncertainty-scale 1 (0: the nominal database only)");
  UncertaintyModel out = model;
  for (InputSpread& s : out.inputs) s.spread *= factor;
  return out;
}

std::array<double, kUncertainInputs * kUncertainInputs> correlation_factor(
    const UncertaintyModel& model) {
  constexpr std::size_t n = kUncertainInputs;
  const auto& c = model.correlation;
  std::array<double, n * n> l{};
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (c[i * n + j] != c[j * n + i] || (i == j && c[i * n + i] != 1.0) ||
          !(std::abs(c[i * n + j]) <= 1.0))
        throw InputError({.channel = "correlation"},
                         "the correlation matrix is not symmetric with a unit diagonal",
                         "give each pair's correlation once, in [-1, 1]");
  for (std::size_t j = 0; j < n; ++j) {
    double d = c[j * n + j];
    for (std::size_t k = 0; k < j; ++k) d -= l[j * n + k] * l[j * n + k];
    if (!(d > 1e-12))
      throw InputError({.channel = "correlation"},
                       "the correlation matrix is not positive definite",
                       "lower the correlations (some inputs are given as near copies)");
    l[j * n + j] = std::sqrt(d);
    for (std::size_t i = j + 1; i < n; ++i) {
      double s = c[i * n + j];
      for (std::size_t k = 0; k < j; ++k) s -= l[i * n + k] * l[j * n + k];
      l[i * n + j] = s / l[j * n + j];
    }
  }
  return l;
}

}  // namespace tailsim::workflows
