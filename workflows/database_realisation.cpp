#include "workflows/database_realisation.h"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "core/input_error.h"
#include "simulator/tail_limits.h"
#include "workflows/sample_random.h"

namespace tailsim::workflows {
namespace {

double input(const InputValues& x, UncertainInput i) { return x[static_cast<std::size_t>(i)]; }

GriddedTable with_values(const GriddedTable& t, std::vector<double> values) {
  return GriddedTable(t.name(), t.unit(), t.description(), t.grid().axes(), std::move(values));
}

GriddedTable scaled_table(const GriddedTable& t, double x) {
  std::vector<double> v = t.values();
  for (double& e : v) e *= 1.0 + x;
  return with_values(t, std::move(v));
}

std::size_t axis_index(const GriddedTable& t, std::string_view name) {
  const std::vector<Axis>& axes = t.grid().axes();
  for (std::size_t d = 0; d < axes.size(); ++d)
    if (axes[d].name == name) return d;
  throw InputError({.channel = t.name()}, "the table has no axis " + std::string(name),
                   "use a database of schema 1.0 (docs/aero-database.md)");
}

// Cm_wb + offset + slope alpha - cg CZ_wb, entry by entry (Cm_wb and CZ_wb on one grid).
GriddedTable realised_cm(const GriddedTable& cm, const GriddedTable& cz, double offset,
                         double slope, double cg) {
  if (cg != 0.0 && !(cm.grid() == cz.grid()))
    throw InputError({.channel = "/wing_body/Cm_wb"},
                     "Cm_wb and CZ_wb lie on different grids: a c.g. shift needs both on one",
                     "give cg_shift no spread for this database");
  const std::size_t a = axis_index(cm, "alpha");
  const TableGrid& g = cm.grid();
  const std::vector<double>& alpha = g.axis(a).breakpoints;
  std::vector<double> v = cm.values();
  for (std::size_t k = 0; k < v.size(); ++k) {
    const double al = alpha[(k / g.stride(a)) % alpha.size()];
    v[k] = v[k] + offset + slope * al - cg * cz.values()[k];
  }
  return with_values(cm, std::move(v));
}

GriddedTable stretched(const GriddedTable& t, double factor) {
  std::vector<Axis> axes = t.grid().axes();
  for (double& b : axes[axis_index(t, "alpha_tail")].breakpoints)
    if (b < 0.0) b *= factor;
  return GriddedTable(t.name(), t.unit(), t.description(), std::move(axes), t.values());
}

TailTables realised_tail(const TailTables& nominal, double lift_scale, double hinge_scale,
                         double stall_shift, const char* ice) {
  double factor = 1.0;
  if (stall_shift != 0.0) {
    const double stall = simulator::tail_stall_angle(nominal, 0.0).alpha_tail;
    factor = 1.0 + stall_shift / stall;
    if (!(stall < 0.0) || !(factor >= 0.5 && factor <= 1.5))
      throw InputError({.channel = std::string("/tail/") + ice + "/CL_t"},
                       "the stall shift moves the tail's stall angle by more than half of it",
                       "lower tail_stall_shift's spread (--uncertainty-scale)");
  }
  const auto stretch = [factor](const GriddedTable& t) {
    return factor == 1.0 ? t : stretched(t, factor);
  };
  return TailTables{stretch(scaled_table(nominal.lift, lift_scale)), stretch(nominal.drag),
                    stretch(nominal.pitching_moment),
                    stretch(scaled_table(nominal.hinge_moment, hinge_scale)), nominal.eta};
}

}  // namespace

InputValues draw_inputs(const UncertaintyModel& model,
                        const std::array<double, kUncertainInputs * kUncertainInputs>& factor,
                        std::uint64_t seed, std::uint64_t sample) {
  constexpr std::size_t n = kUncertainInputs;
  SampleRandom random(seed, sample);
  std::array<double, n> u{};
  for (double& e : u) e = random.normal();
  InputValues x{};
  for (std::size_t i = 0; i < n; ++i) {
    double z = 0.0;
    for (std::size_t k = 0; k <= i; ++k) z += factor[i * n + k] * u[k];
    const InputSpread& s = model.inputs[i];
    x[i] = s.distribution == InputDistribution::normal
               ? s.spread * z
               : s.spread * (1.0 - std::erfc(z / std::sqrt(2.0)));  // h (2 Phi(z) - 1)
  }
  return x;
}

AeroDatabase realised_database(const AeroDatabase& nominal, const InputValues& x) {
  using enum UncertainInput;
  const double cg = input(x, cg_shift);
  const WingBodyTables& wb = nominal.wing_body();
  WingBodyTables wing_body{
      wb.cx,
      scaled_table(wb.cz, input(x, cz_wb_scale)),
      realised_cm(wb.cm, wb.cz, input(x, cm_wb_offset), input(x, cm_wb_alpha_slope), cg),
      wb.cz_q,
      scaled_table(wb.cm_q, input(x, cmq_wb_scale)),
      wb.cm0_trim_bias};
  TailGeometry tail = nominal.tail_geometry();
  tail.arm -= cg * nominal.wing().chord;
  const TailTables clean =
      realised_tail(nominal.tail(IceState::clean), input(x, tail_lift_scale),
                    input(x, tail_hinge_scale), input(x, tail_stall_shift_clean), "clean");
  const TailTables iced =
      realised_tail(nominal.tail(IceState::iced), input(x, tail_lift_scale),
                    input(x, tail_hinge_scale), input(x, tail_stall_shift_iced), "iced");
  const DownwashTables& dw = nominal.downwash();
  DownwashTables downwash{scaled_table(dw.epsilon, input(x, downwash_scale)),
                          scaled_table(dw.depsilon_dalpha, input(x, downwash_scale))};
  return AeroDatabase(nominal.identity(), nominal.wing(), tail, std::move(wing_body), clean, iced,
                      std::move(downwash), nominal.lateral(), DatabaseEnvelope{},
                      nominal.mass_properties());
}

double realised_weight(double nominal_lb, const InputValues& x) {
  return nominal_lb * (1.0 + input(x, UncertainInput::weight_scale));
}

}  // namespace tailsim::workflows
