#include "database_builder/tail_3d_correction.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include "core/input_error.h"

namespace tailsim::database_builder {
namespace {

using units::kDegree;
constexpr double kPi = std::numbers::pi;
// The seed (§3.3) takes the section hinge-moment and lift slopes between these angles.
constexpr double kSlopeAlphaA = 0.0;
constexpr double kSlopeAlphaB = 4.0 * kDegree;
// Deflections in the constants and in the data are typed to 0.1 deg; 1e-6 rad (6e-5 deg)
// tells them apart while absorbing deg -> rad rounding.
constexpr double kSameAngle = 1e-6;

InputError tail_error(const std::string& channel, std::string problem, std::string fix) {
  InputLocation where;
  where.channel = channel;
  return InputError(std::move(where), std::move(problem), std::move(fix));
}

double deg(double rad) { return units::rad_to_deg(rad); }

/// One deflection's column of a section table, linear in alpha, held at the ends.
class Column {
 public:
  Column(const std::vector<double>& alpha, std::vector<double> values)
      : alpha_(alpha), v_(std::move(values)) {}
  double operator[](std::size_t i) const { return v_[i]; }
  double at(double a) const {
    if (alpha_.size() == 1 || a <= alpha_.front()) return v_.front();
    if (a >= alpha_.back()) return v_.back();
    const std::size_t k = static_cast<std::size_t>(
                              std::upper_bound(alpha_.begin(), alpha_.end(), a) - alpha_.begin()) -
                          1;
    const double t = (a - alpha_[k]) / (alpha_[k + 1] - alpha_[k]);
    return (1.0 - t) * v_[k] + t * v_[k + 1];  // exact at both ends of the cell
  }

 private:
  const std::vector<double>& alpha_;
  std::vector<double> v_;
};

Column column(const GriddedTable& table, std::size_t j) {
  const std::vector<double>& alpha = table.grid().axis(0).breakpoints;
  const std::size_t nd = table.grid().axis(1).breakpoints.size();
  std::vector<double> v(alpha.size());
  for (std::size_t i = 0; i < alpha.size(); ++i) v[i] = table.values()[i * nd + j];
  return Column(alpha, std::move(v));
}

void check_grids(const SectionTables& s) {
  for (const GriddedTable* t : {&s.cl, &s.cd, &s.cm, &s.ch}) {
    const auto& axes = t->grid().axes();
    if (axes.size() != 2 || axes[0].unit != "rad" || axes[1].unit != "rad")
      throw tail_error(t->name(), "a section table needs two axes (alpha, elevator) in rad",
                       "give the section coefficients over alpha and elevator in rad");
    if (axes[0].breakpoints != s.cl.grid().axis(0).breakpoints ||
        axes[1].breakpoints != s.cl.grid().axis(1).breakpoints)
      throw tail_error(t->name(), fmt::format("the grid differs from that of {}", s.cl.name()),
                       "give Cl, Cd, Cm and Ch on the same alpha and elevator breakpoints");
  }
}

const DeflectionConstants& constants_for(const Tail3dOptions& options, double elevator,
                                         const std::string& table) {
  for (const DeflectionConstants& c : options.deflections)
    if (std::abs(c.elevator - elevator) <= kSameAngle) return c;
  throw tail_error(table, fmt::format("no Appendix D constants for elevator {} deg", deg(elevator)),
                   "add DeflectionConstants for every tested deflection to the options");
}

struct LineFit {
  double slope, alpha_zero;
};

LineFit fit_linear_range(const std::vector<double>& alpha, const Column& cl, double lo, double hi,
                         const std::string& where) {
  std::vector<std::size_t> inside;
  for (std::size_t i = 0; i < alpha.size(); ++i)
    if (alpha[i] >= lo - kSameAngle && alpha[i] <= hi + kSameAngle) inside.push_back(i);
  if (inside.size() < 2)
    throw tail_error(where,
                     fmt::format("fewer than two points in the linear alpha range "
                                 "{}..{} deg",
                                 deg(lo), deg(hi)),
                     "widen the deflection's linear alpha range");
  double ma = 0, mc = 0;
  for (const std::size_t i : inside) {
    ma += alpha[i];
    mc += cl[i];
  }
  ma /= static_cast<double>(inside.size());
  mc /= static_cast<double>(inside.size());
  double saa = 0, sac = 0;
  for (const std::size_t i : inside) {
    saa += (alpha[i] - ma) * (alpha[i] - ma);
    sac += (alpha[i] - ma) * (cl[i] - mc);
  }
  const double slope = sac / saa;
  if (!(std::abs(slope) > 0.0))
    throw tail_error(where, "the section lift has no slope in the linear alpha range",
                     "check the section data and the deflection's linear alpha range");
  return {slope, ma - mc / slope};
}

// Mean slope of y over the deflections next to j (one-sided at the ends), per rad.
double deflection_slope(const std::vector<double>& delta, const std::vector<double>& y,
                        std::size_t j) {
  const std::size_t lo = j > 0 ? j - 1 : j;
  const std::size_t hi = j + 1 < delta.size() ? j + 1 : j;
  if (lo + 1 == hi) return (y[hi] - y[lo]) / (delta[hi] - delta[lo]);  // an end
  return 0.5 * ((y[j] - y[lo]) / (delta[j] - delta[lo]) + (y[hi] - y[j]) / (delta[hi] - delta[j]));
}

double floored(double ratio, double floor) {
  return std::isfinite(ratio) ? std::max(floor, ratio) : floor;
}

GriddedTable output_table(const GriddedTable& like, std::string name, std::string description,
                          std::vector<double> values) {
  std::vector<Axis> axes = like.grid().axes();
  axes[0].name = "alpha_t";
  return GriddedTable(std::move(name), "1", std::move(description), std::move(axes),
                      std::move(values));
}

}  // namespace

double helmbold_lift_slope(double aspect_ratio, double section_slope_per_rad) {
  const double k = 2.0 * kPi * aspect_ratio / section_slope_per_rad;
  return 2.0 * kPi * aspect_ratio / (2.0 + std::sqrt(k * k + 4.0));
}

namespace {
DeflectionConstants row(double elevator_deg, double lin_lo, double lin_hi, double fair_lo,
                        double fair_hi, double cla_factor, double clmax_factor) {
  return {elevator_deg * kDegree, lin_lo * kDegree, lin_hi * kDegree, fair_lo * kDegree,
          fair_hi * kDegree,      cla_factor,       clmax_factor};
}
}  // namespace

std::vector<DeflectionConstants> appendix_d_baseline() {
  return {row(-26.6, -12, 4, 4, 8, 1.10, 1.00),  row(-20.0, -12, 8, -4, 8, 1.10, 1.00),
          row(-10.0, -15, 4, -8, 4, 1.10, 1.00), row(0.0, -15, 4, -8, 0, 1.04, 1.03),
          row(10.0, -12, 4, -8, 0, 0.99, 1.00),  row(14.2, -12, 4, -8, 0, 0.99, 1.00)};
}

std::vector<DeflectionConstants> appendix_d_lewice() {
  return {row(-26.6, -2, 4, 0, 4, 1.10, 1.00),  row(-20.0, -2, 8, 0, 4, 1.10, 1.00),
          row(-10.0, -4, 4, -3, 0, 1.10, 1.00), row(0.0, -6, 4, -4, 0, 1.04, 1.03),
          row(10.0, -8, 0, -4, -4, 0.99, 1.00), row(14.2, -8, 0, -4, -4, 0.99, 1.00)};
}

TailTables correct_to_3d(const SectionTables& section, const Tail3dOptions& options) {
  check_grids(section);
  const double A = options.geometry.aspect_ratio;
  if (!(A > 0.0) || std::isinf(A) || std::isnan(A))
    throw tail_error("aspect_ratio",
                     fmt::format("tail aspect ratio {} is not positive and "
                                 "finite",
                                 A),
                     "give the tail aspect ratio (4.35 for the Twin Otter)");
  const std::vector<double>& alpha = section.cl.grid().axis(0).breakpoints;
  const std::vector<double>& delta = section.cl.grid().axis(1).breakpoints;
  const std::size_t na = alpha.size(), nd = delta.size();
  if (options.hinge_moment &&
      (nd < 2 || alpha.front() > kSlopeAlphaA || alpha.back() < kSlopeAlphaB))
    throw tail_error(section.ch.name(),
                     "the hinge-moment correction needs two or more "
                     "deflections and data from alpha 0 to 4 deg",
                     "switch hinge_moment off or add runs");

  std::vector<double> cl3(na * nd), cd3(na * nd), cm3(na * nd), ch3(na * nd);
  std::vector<DeflectionSummary> summary(nd);
  std::vector<double> cl_a(nd), cl_b(nd), ch_a(nd), ch_b(nd);

  for (std::size_t j = 0; j < nd; ++j) {
    const std::string where =
        fmt::format("{} at elevator {} deg", section.cl.name(), deg(delta[j]));
    const DeflectionConstants& c = constants_for(options, delta[j], section.cl.name());
    const Column cl = column(section.cl, j);
    const LineFit fit = fit_linear_range(alpha, cl, c.alpha_linear_min, c.alpha_linear_max, where);
    double slope3 = options.lift_slope ? helmbold_lift_slope(A, fit.slope) : fit.slope;
    if (options.small_chord) slope3 *= c.cl_alpha_factor;
    const double ratio = slope3 / fit.slope;
    for (std::size_t i = 0; i < na; ++i) cl3[i * nd + j] = ratio * cl[i];

    DeflectionSummary& s = summary[j];
    s.elevator = delta[j];
    s.cl_alpha_2d = fit.slope;
    s.cl_alpha_3d = slope3;
    s.alpha_zero_lift = fit.alpha_zero;

    for (const bool negative : {true, false}) {
      std::size_t k = 0;
      for (std::size_t i = 1; i < na; ++i)
        if (negative ? cl[i] < cl[k] : cl[i] > cl[k]) k = i;
      if (!options.stall || k == 0 || k + 1 == na) continue;  // no stall inside the data
      StallPoint p;
      p.alpha_2d = alpha[k];
      p.cl_max_2d = cl[k];
      p.cl_max_3d = options.cl_max_ratio * (options.small_chord ? c.cl_max_factor : 1.0) * cl[k];
      p.alpha_3d = p.cl_max_3d / slope3 + fit.alpha_zero +
                   (negative ? options.delta_alpha_cl_max : -options.delta_alpha_cl_max);
      const double fair = negative ? c.alpha_fairing_min : c.alpha_fairing_max;
      if (negative ? !(p.alpha_3d < fair) : !(p.alpha_3d > fair))
        throw tail_error(where,
                         fmt::format("the 3-D stall alpha {:.2f} deg does not lie "
                                     "beyond the fairing alpha {} deg",
                                     deg(p.alpha_3d), deg(fair)),
                         "check the deflection's fairing alpha range and linear range");
      const double cl_fair = ratio * cl.at(fair);
      const double shift = p.alpha_3d - p.alpha_2d;
      for (std::size_t i = 0; i < na; ++i) {
        if (negative ? !(alpha[i] < fair) : !(alpha[i] > fair)) continue;
        const bool before_stall = negative ? alpha[i] >= p.alpha_3d : alpha[i] <= p.alpha_3d;
        cl3[i * nd + j] = before_stall ? cl_fair + (alpha[i] - fair) / (p.alpha_3d - fair) *
                                                       (p.cl_max_3d - cl_fair)
                                       : p.cl_max_3d / p.cl_max_2d * cl.at(alpha[i] - shift);
      }
      (negative ? s.negative_stall : s.positive_stall) = p;
    }

    const Column ch = column(section.ch, j);
    cl_a[j] = cl.at(kSlopeAlphaA);
    cl_b[j] = cl.at(kSlopeAlphaB);
    ch_a[j] = ch.at(kSlopeAlphaA);
    ch_b[j] = ch.at(kSlopeAlphaB);
    s.ch_alpha_2d = (ch_b[j] - ch_a[j]) / (kSlopeAlphaB - kSlopeAlphaA);
  }

  // Hinge moment: factors per deflection, then rotation about alpha = 0 and the shift.
  const double induced = 2.0 / (A + 2.0);
  for (std::size_t j = 0; j < nd; ++j) {
    DeflectionSummary& s = summary[j];
    double ka = 1.0, kd = 1.0;
    if (options.hinge_moment) {
      s.ch_delta_2d = 0.5 * (deflection_slope(delta, ch_a, j) + deflection_slope(delta, ch_b, j));
      s.cl_delta_2d = 0.5 * (deflection_slope(delta, cl_a, j) + deflection_slope(delta, cl_b, j));
      const double alpha_delta = -s.cl_delta_2d / s.cl_alpha_2d;  // (d alpha/d delta) at Cl
      const double cha3 = A / (A + 2.0) * s.ch_alpha_2d + options.delta_ch_alpha;
      const double chd3 =
          s.ch_delta_2d + alpha_delta * s.ch_alpha_2d * induced + options.delta_ch_delta;
      ka = floored(cha3 / s.ch_alpha_2d, options.ch_alpha_floor);
      kd = floored(chd3 / s.ch_delta_2d, options.ch_delta_floor);
    }
    if (options.horn) ka *= options.horn_ch_alpha, kd *= options.horn_ch_delta;
    s.ch_alpha_factor = ka;
    s.ch_delta_factor = kd;
  }
  std::size_t j0 = 0;
  for (std::size_t j = 1; j < nd; ++j)
    if (std::abs(delta[j]) < std::abs(delta[j0])) j0 = j;
  std::vector<double> shift(nd, 0.0);
  for (std::size_t j = j0 + 1; j < nd; ++j)
    shift[j] = shift[j - 1] + (summary[j].ch_delta_factor - 1.0) * (ch_a[j] - ch_a[j - 1]);
  for (std::size_t j = j0; j-- > 0;)
    shift[j] = shift[j + 1] + (summary[j].ch_delta_factor - 1.0) * (ch_a[j] - ch_a[j + 1]);

  const double cm_factor = options.pitching_moment ? A / (A + 2.0) : 1.0;
  const double oswald = options.oswald_efficiency;
  for (std::size_t j = 0; j < nd; ++j) {
    const Column cd = column(section.cd, j);
    const double ka = summary[j].ch_alpha_factor;
    for (std::size_t i = 0; i < na; ++i) {
      const std::size_t n = i * nd + j;
      const double CL = cl3[n];
      cd3[n] = options.induced_drag
                   ? cd.at(alpha[i] - CL / (kPi * A)) + CL * CL / (kPi * oswald * A)
                   : cd[i];
      cm3[n] = cm_factor * section.cm.values()[n];
      const double h = section.ch.values()[n];
      ch3[n] = h + (ka - 1.0) * (h - ch_a[j]) + shift[j];
    }
  }

  const auto describe = [](const char* what) {
    return fmt::format("{}, 3-D tail from section data (Hiltner 1998 §3.3, Appendix D)", what);
  };
  return {
      output_table(section.cl, "tail_CL", describe("lift coefficient"), std::move(cl3)),
      output_table(section.cd, "tail_CD", describe("drag coefficient"), std::move(cd3)),
      output_table(section.cm, "tail_Cm", describe("pitching-moment coefficient"), std::move(cm3)),
      output_table(section.ch, "tail_Ch", describe("elevator hinge-moment coefficient"),
                   std::move(ch3)),
      std::move(summary)};
}

}  // namespace tailsim::database_builder
