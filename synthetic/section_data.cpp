#include "synthetic/section_data.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/units.h"

namespace tailsim::synthetic {

using namespace windtunnel_data;

namespace {

// Angles in degrees throughout this file, as the seed prints them; SI at the end.

// Per deflection: section clalpha (1/deg), linear alpha range (deg), hinge chalpha (1/deg)
// and the section Ch at alpha = 0. Twin Otter: Appendix D (the Ch at alpha = 0 is the
// scan's third hinge column, read as reference-facts §3 says). chdelta is not used: a run
// has one deflection.
struct AppendixD {
  double cl_alpha, linear_lo, linear_hi, ch_alpha, ch_at_zero;
};
using DeflectionTable = std::vector<AppendixD>;

enum class Rise { none, abrupt, gradual };

struct Shape {
  const char* name;
  const char* tag;
  DeflectionTable table;
  double stall_alpha, stall_cl;  // published, de = 0, the higher speed
  double post_drop, post_width;  // post-stall lift recovery and its alpha scale (deg)
  double positive_rounding;      // deg from the linear range's top to the positive stall
  double cd0;
  Rise rise;
  bool low_speed_shift;  // the low speed stalls low_speed_stall_shift deg higher
};

struct TunnelSpeed {
  int knots;
  double reynolds;
  bool low;
};

// One synthetic section family: its deflections, ice shapes, published feature points and
// model choices (docs/windtunnel-data.md says why each). Index fields name a deflection
// (into `deflections`) or a shape (into `shapes`).
struct SectionFamily {
  std::vector<double> deflections;
  std::vector<Shape> shapes;
  std::size_t zero;         // de = 0
  std::size_t flap_index;   // the deflection whose iced stall fixes the flap lift
  std::size_t top_index;    // the largest positive deflection (the hinge-excess feature)
  std::size_t iced_shape;   // the iced shape of the flap-lift and hinge-excess features
  std::size_t clean_shape;  // the clean shape of the hinge-excess feature
  // Published (or published-like) feature points.
  double flap_stall_alpha, flap_stall_cl;  // iced, at deflections[flap_index]
  double flap_rise_start;                  // gradual rise start there
  double top_peak_alpha, top_peak_excess;  // iced Ch over clean at deflections[top_index]
  double ice_hinge_rise;                   // the rise at stall up to de = 0
  double low_speed_stall_shift;            // deg
  // Model choices.
  double cl_at_zero;         // Cl at alpha = 0, de = 0
  double flap_saturation;    // deg, flap lift ~ tanh(de / saturation)
  double abrupt_rise_width;  // deg, the abrupt hinge rise
  double gradual_rise_end;   // deg past stall, the gradual hinge rise complete
  double neighbour_gap;      // deg: grid points this close to stall dropped
  double cm_zero, cm_flap;   // section Cm at the quarter chord: cm_zero + cm_flap flap(de)
  std::vector<TunnelSpeed> speeds;
  // Labels.
  const char* date;
  const char* title;
  const char* source;
  const char* generator;
  const char* facility;
  const char* section;
};

// The OSU Twin Otter tailplane (model 1): Appendix D per deflection -26.6, -20, -10, 0, 10,
// 14.2 deg; published features of seed §3.2.1 and reference-facts §2.
const SectionFamily& twin_otter_family() {
  static const SectionFamily f = [] {
    const DeflectionTable baseline{
        {0.0527, -12, 4, -0.00352, 0.0531}, {0.0547, -12, 8, -0.00280, 0.0449},
        {0.0621, -15, 4, -0.00334, 0.0529}, {0.0797, -15, 4, -0.00278, 0.0097},
        {0.0960, -12, 4, -0.00232, 0.0613}, {0.0917, -12, 4, -0.00162, 0.0659}};
    const DeflectionTable lewice{
        {0.0618, -2, 4, -0.00211, 0.0473}, {0.0673, -2, 8, -0.00535, 0.0427},
        {0.0767, -4, 4, -0.01200, 0.0517}, {0.0831, -6, 4, -0.00936, 0.0161},
        {0.0916, -8, 0, -0.00230, 0.0518}, {0.0877, -8, 0, -0.00378, 0.0643}};
    SectionFamily s;
    s.deflections = {-26.6, -20.0, -10.0, 0.0, 10.0, 14.2};
    // S&C uses LEWICE's Appendix D constants: the seed finds "little difference" between
    // the two shapes and Appendix D lists only Baseline and LEWICE.
    s.shapes = {
        {"baseline", "baseline", baseline, -18.6, -1.30, 0.35, 3.0, 5.0, 0.0090, Rise::none, true},
        {"S&C", "sc", lewice, -8.2, -0.64, 0.15, 1.5, 4.0, 0.0200, Rise::abrupt, false},
        {"LEWICE", "lewice", lewice, -8.2, -0.60, 0.12, 3.0, 4.0, 0.0250, Rise::gradual, false}};
    s.zero = 3;
    s.flap_index = 1;
    s.top_index = 5;
    s.iced_shape = 2;
    s.clean_shape = 0;
    s.flap_stall_alpha = -4.32;
    s.flap_stall_cl = -1.21;
    s.flap_rise_start = -2.3;
    s.top_peak_alpha = -14.0;
    s.top_peak_excess = 0.05;
    s.ice_hinge_rise = 0.02;
    s.low_speed_stall_shift = 2.0;  // 60 kt stalls 2 deg higher (Baseline)
    s.cl_at_zero = 0.0;
    s.flap_saturation = 35.0;
    s.abrupt_rise_width = 0.6;
    s.gradual_rise_end = 2.0;
    s.neighbour_gap = 0.65;
    s.cm_zero = 0.01;
    s.cm_flap = -0.0075;
    s.speeds = {{100, 4.8e6, false}, {60, 2.7e6, true}};
    s.date = "2026-12-12";
    s.title = "SYNTHETIC OSU 7x10 Twin Otter tailplane section 1: Baseline, S&C, LEWICE";
    s.source =
        "SYNTHETIC data reproducing the published features of the OSU Twin Otter tailplane "
        "tests (Hiltner 1998 sec. 3.2 and Appendix D); not measured";
    // The path is where model 1 was first written (now synthetic/section_data.cpp); it
    // stays so that the shipped data set regenerates byte for byte. A new model gets a new
    // number.
    s.generator =
        "tailsim_generate_section_data (windtunnel_data/synthetic_section_data.cpp) model 1";
    s.facility = "OSU 7x10 LSWT";
    s.section = "section1";
    return s;
  }();
  return f;
}

// The SYNTHETIC trainer's tailplane (model 2): a thinner symmetric section (9 % thick,
// published-like light-single numbers, no real tests behind it) with a 38 % chord plain
// elevator, deflections -25, -15, -5, 0, 10, 20 deg; an earlier clean stall (-14 deg,
// Clmax -1.15) and a glaze horn ice shape (stall -6 deg at de = 0, Cl -0.48) whose hinge
// rise is abrupt. Hinge moments restoring at every deflection (Ch falls with de).
const SectionFamily& trainer_family() {
  static const SectionFamily f = [] {
    const DeflectionTable clean{
        {0.0700, -7, 4, -0.00420, 0.1000},   {0.0820, -9, 5, -0.00380, 0.0620},
        {0.0920, -11, 6, -0.00340, 0.0220},  {0.0950, -11, 6, -0.00320, 0.0000},
        {0.0930, -12, 4, -0.00300, -0.0420}, {0.0860, -12, 2, -0.00280, -0.0800}};
    const DeflectionTable glaze{
        {0.0720, -1, 4, -0.00300, 0.1050},   {0.0760, -2, 5, -0.00420, 0.0670},
        {0.0840, -3.5, 5, -0.00600, 0.0280}, {0.0880, -4.5, 5, -0.00650, 0.0060},
        {0.0880, -6, 2, -0.00520, -0.0360},  {0.0840, -7.5, 0, -0.00470, -0.0740}};
    SectionFamily s;
    s.deflections = {-25.0, -15.0, -5.0, 0.0, 10.0, 20.0};
    s.shapes = {
        {"clean", "clean", clean, -14.0, -1.15, 0.30, 2.5, 4.0, 0.0080, Rise::none, true},
        {"glaze", "glaze", glaze, -6.0, -0.48, 0.10, 1.2, 3.0, 0.0300, Rise::abrupt, false}};
    s.zero = 3;
    s.flap_index = 1;
    s.top_index = 5;
    s.iced_shape = 1;
    s.clean_shape = 0;
    s.flap_stall_alpha = -3.5;
    s.flap_stall_cl = -1.00;
    s.flap_rise_start = -3.5;  // not used: the glaze rise is abrupt
    s.top_peak_alpha = -15.0;
    s.top_peak_excess = 0.06;
    s.ice_hinge_rise = 0.03;
    s.low_speed_stall_shift = 1.5;
    s.cl_at_zero = 0.0;  // symmetric section
    s.flap_saturation = 30.0;
    s.abrupt_rise_width = 0.8;
    s.gradual_rise_end = 2.0;
    s.neighbour_gap = 0.65;
    s.cm_zero = 0.0;  // symmetric section
    s.cm_flap = -0.0085;
    s.speeds = {{90, 2.2e6, false}, {55, 1.35e6, true}};
    s.date = "2026-12-24";
    s.title = "SYNTHETIC trainer tailplane section (not a real aircraft): clean, glaze ice";
    s.source =
        "SYNTHETIC data of a SYNTHETIC single-engine trainer's tailplane (published-like "
        "light-single features: 9 % symmetric section, 38 % chord elevator, glaze horn ice); "
        "not measured, not a real aircraft";
    s.generator = "tailsim_generate_section_data (synthetic/section_data.cpp) model 2";
    s.facility = "synthetic tunnel";
    s.section = "trainer_tail";
    return s;
  }();
  return f;
}

double flap(const SectionFamily& f, double de) {
  return f.flap_saturation * std::tanh(de / f.flap_saturation);
}

double smoothstep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// Stall alpha moves by this per degree of elevator: through the iced shape's stall at
// de = 0 and the published iced stall at deflections[flap_index] (Twin Otter LEWICE: -8.2
// at 0, -4.32 at -20).
double stall_per_deflection(const SectionFamily& f) {
  return (f.flap_stall_alpha - f.shapes[f.iced_shape].stall_alpha) / f.deflections[f.flap_index];
}

double stall_alpha(const SectionFamily& f, const Shape& s, double de) {
  return s.stall_alpha + stall_per_deflection(f) * de;
}

// Share of the linear extrapolation a*d that the rounding gives up by the stall:
// Cl_s = Cl_lin(alpha_s) + f*a*d, with the rounding exponent n = 1/(1 - f).
double rounding_share(const SectionFamily& f, const Shape& s) {
  const AppendixD& d = s.table[f.zero];
  const double span = d.linear_lo - s.stall_alpha;
  return (s.stall_cl - f.cl_at_zero - d.cl_alpha * s.stall_alpha) / (d.cl_alpha * span);
}

// Flap lift per degree of tanh-saturated deflection, from the iced stall at
// deflections[flap_index].
double flap_lift_slope(const SectionFamily& f) {
  const Shape& s = f.shapes[f.iced_shape];
  const AppendixD& d = s.table[f.flap_index];
  const double span = d.linear_lo - f.flap_stall_alpha;
  const double cl0 =
      f.flap_stall_cl - d.cl_alpha * f.flap_stall_alpha - rounding_share(f, s) * d.cl_alpha * span;
  return (cl0 - f.cl_at_zero) / flap(f, f.deflections[f.flap_index]);
}

struct RunModel {
  const SectionFamily* family;
  const Shape* shape;
  AppendixD d;
  double de, cl0, n, f;
  double lo, hi, alpha_s, alpha_sp;    // linear range and the two stalls (deg)
  double hinge_end, rise_start, rise;  // hinge linear down to hinge_end; the ice rise
};

// Where the hinge line stops (deg): at stall, before it by the rise's width.
double hinge_end(const SectionFamily& f, const Shape& s, double alpha_s) {
  switch (s.rise) {
    case Rise::none: return alpha_s;
    case Rise::abrupt: return alpha_s - f.abrupt_rise_width;
    case Rise::gradual: return alpha_s - f.gradual_rise_end;
  }
  return alpha_s;
}

RunModel run_model(const SectionFamily& fam, const Shape& s, std::size_t i, bool low_speed,
                   double hinge_rise) {
  RunModel m{};
  m.family = &fam;
  m.shape = &s;
  m.d = s.table[i];
  m.de = fam.deflections[i];
  const double shift = low_speed && s.low_speed_shift ? fam.low_speed_stall_shift : 0.0;
  m.cl0 = fam.cl_at_zero + flap_lift_slope(fam) * flap(fam, m.de);
  m.f = rounding_share(fam, s);
  m.n = 1.0 / (1.0 - m.f);
  m.lo = m.d.linear_lo + shift;
  m.hi = m.d.linear_hi - shift;
  m.alpha_s = stall_alpha(fam, s, m.de) + shift;
  m.alpha_sp = m.hi + s.positive_rounding;
  if (!(m.alpha_s < m.lo) || !(m.f > 0.0 && m.f < 1.0)) {
    throw std::logic_error(
        fmt::format("synthetic section model infeasible for {} at {} deg", s.name, m.de));
  }
  m.hinge_end = hinge_end(fam, s, m.alpha_s);
  switch (s.rise) {
    case Rise::none: break;
    case Rise::abrupt: m.rise_start = m.alpha_s; break;
    case Rise::gradual:
      // Starts this far before stall (as at deflections[flap_index]), never inside the
      // linear range.
      m.rise_start = std::min(m.alpha_s + (fam.flap_rise_start - fam.flap_stall_alpha), m.lo);
      break;
  }
  if (s.rise != Rise::none) {
    // ice_hinge_rise up to de = 0, growing linearly to the top deflection's size: the seed
    // finds the rise "greater for positive deflection".
    m.rise = fam.ice_hinge_rise + std::max(0.0, m.de) / fam.deflections[fam.top_index] *
                                      (hinge_rise - fam.ice_hinge_rise);
  }
  return m;
}

double lift(const RunModel& m, double alpha) {
  const double a = m.d.cl_alpha;
  const auto linear = [&](double x) { return m.cl0 + a * x; };
  const Shape& s = *m.shape;
  const double d_neg = m.lo - m.alpha_s;
  const double d_pos = m.alpha_sp - m.hi;
  const double cl_s = linear(m.alpha_s) + m.f * a * d_neg;
  const double cl_sp = linear(m.alpha_sp) - m.f * a * d_pos;
  if (alpha < m.alpha_s) {
    const double x = (m.alpha_s - alpha) / s.post_width;
    return cl_s + s.post_drop * (1.0 - std::exp(-x * x));
  }
  if (alpha < m.lo) {
    return cl_s + a / (m.n * std::pow(d_neg, m.n - 1.0)) * std::pow(alpha - m.alpha_s, m.n);
  }
  if (alpha <= m.hi) return linear(alpha);
  if (alpha <= m.alpha_sp) {
    return cl_sp - a / (m.n * std::pow(d_pos, m.n - 1.0)) * std::pow(m.alpha_sp - alpha, m.n);
  }
  const double x = (alpha - m.alpha_sp) / s.post_width;
  return cl_sp - s.post_drop * (1.0 - std::exp(-x * x));
}

// 0 in attached flow, going smoothly to +1 past the download stall, -1 past the positive one.
double separation(const RunModel& m, double alpha) {
  const double below = std::max(0.0, m.alpha_s - alpha) / m.shape->post_width;
  const double above = std::max(0.0, alpha - m.alpha_sp) / m.shape->post_width;
  return (1.0 - std::exp(-below * below)) - (1.0 - std::exp(-above * above));
}

// Profile drag plus separated-flow drag rising smoothly (C1) past either stall to 0.3,
// near the flat-plate 2 sin^2(alpha) = 0.33 at 24 deg.
double drag(const RunModel& m, double alpha, double cl) {
  const double below = std::max(0.0, m.alpha_s - alpha) / 5.0;
  const double above = std::max(0.0, alpha - m.alpha_sp) / 5.0;
  return m.shape->cd0 + 2.0e-5 * m.de * m.de + 0.008 * cl * cl +
         0.3 * (2.0 - std::exp(-below * below) - std::exp(-above * above));
}

double moment(const RunModel& m, double alpha) {
  // About the quarter chord, the aerodynamic centre: no alpha term in attached flow.
  const SectionFamily& f = *m.family;
  return f.cm_zero + f.cm_flap * flap(f, m.de) + 0.06 * separation(m, alpha);
}

// The alpha argument of the hinge line: alpha, flattening over `relax` deg past hinge_end.
double hinge_alpha(double alpha, double end, double relax) {
  if (alpha >= end) return alpha;
  return end - relax * (1.0 - std::exp(-(end - alpha) / relax));
}

double hinge(const RunModel& m, double alpha, double relax) {
  double ch = m.d.ch_at_zero + m.d.ch_alpha * hinge_alpha(alpha, m.hinge_end, relax);
  if (m.shape->rise != Rise::none) {
    ch += m.rise * smoothstep((m.rise_start - alpha) / (m.rise_start - m.hinge_end));
  }
  return ch;
}

// Past its hinge break the iced Ch flattens while clean Ch keeps rising, so the excess over
// clean at the top deflection peaks where the slopes meet: ch_i*exp(-(end - alpha)/relax) =
// ch_c. That fixes `relax` from the published peak alpha; the rise size then follows from
// the published peak excess.
struct HingeConstants {
  double relax, rise_top;
};

HingeConstants hinge_constants(const SectionFamily& f) {
  const Shape& iced_shape = f.shapes[f.iced_shape];
  const AppendixD& iced = iced_shape.table[f.top_index];
  const AppendixD& clean = f.shapes[f.clean_shape].table[f.top_index];
  const double end =
      hinge_end(f, iced_shape, stall_alpha(f, iced_shape, f.deflections[f.top_index]));
  const double relax = (end - f.top_peak_alpha) / std::log(iced.ch_alpha / clean.ch_alpha);
  const double iced_alpha = hinge_alpha(f.top_peak_alpha, end, relax);
  const double rise = f.top_peak_excess - (iced.ch_at_zero - clean.ch_at_zero) -
                      iced.ch_alpha * iced_alpha + clean.ch_alpha * f.top_peak_alpha;
  return {relax, rise};
}

// -24 .. +12 deg in 1-deg steps, plus the stall (dropping grid points within the
// neighbour gap of it, as a tunnel run spaces points near stall) and the hinge-rise start.
std::vector<double> alpha_grid(const RunModel& m) {
  std::vector<double> grid;
  for (int a = -24; a <= 12; ++a) {
    if (std::abs(a - m.alpha_s) >= m.family->neighbour_gap) grid.push_back(a);
  }
  grid.push_back(m.alpha_s);
  if (m.shape->rise == Rise::gradual && std::abs(m.rise_start - std::round(m.rise_start)) > 1e-9) {
    grid.push_back(m.rise_start);
  }
  std::sort(grid.begin(), grid.end());
  return grid;
}

// Standard normal from the engine's raw 64-bit output (Box-Muller), so the sequence does
// not depend on the standard library's distribution algorithms.
double normal(std::mt19937_64& engine) {
  const double u1 = (static_cast<double>(engine() >> 11) + 1.0) * 0x1.0p-53;  // (0, 1]
  const double u2 = static_cast<double>(engine() >> 11) * 0x1.0p-53;          // [0, 1)
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

std::string run_id(const Shape& s, int knots, double de) {
  const char* sign = de < 0 ? "m" : de > 0 ? "p" : "";
  return fmt::format("{}_{}kt_{}{:g}", s.tag, knots, sign, std::abs(de));
}

SectionDataSet synthetic_section_data(const SectionFamily& f, const SyntheticOptions& options) {
  const HingeConstants hc = hinge_constants(f);
  std::mt19937_64 engine(options.seed);
  const double noise = options.noise ? 1.0 : 0.0;
  Provenance provenance;
  provenance.source = f.source;
  provenance.date = f.date;
  provenance.synthetic = true;
  provenance.generator = f.generator;
  provenance.seed = options.seed;

  SectionDataSet data;
  data.title = f.title;
  for (const TunnelSpeed& v : f.speeds) {
    for (const Shape& s : f.shapes) {
      for (std::size_t i = 0; i < f.deflections.size(); ++i) {
        const RunModel m = run_model(f, s, i, v.low, hc.rise_top);
        SectionRun r;
        r.id = run_id(s, v.knots, m.de);
        r.facility = f.facility;
        r.section = f.section;
        r.ice = s.name;
        r.speed = v.knots * units::kKnot;
        r.reynolds = v.reynolds;
        r.elevator = units::deg_to_rad(m.de);
        r.provenance = provenance;
        for (const double alpha : alpha_grid(m)) {
          const double cl = lift(m, alpha) + noise * 2e-4 * normal(engine);
          r.alpha.push_back(units::deg_to_rad(alpha));
          r.cl.push_back(cl);
          r.cd.push_back(drag(m, alpha, cl) + noise * 1e-4 * normal(engine));
          r.cm.push_back(moment(m, alpha) + noise * 2e-4 * normal(engine));
          r.ch.push_back(hinge(m, alpha, hc.relax) + noise * 1e-4 * normal(engine));
        }
        data.runs.push_back(std::move(r));
      }
    }
  }
  return data;
}

}  // namespace

SectionDataSet synthetic_osu_twin_otter(const SyntheticOptions& options) {
  return synthetic_section_data(twin_otter_family(), options);
}

SectionDataSet synthetic_trainer_tail(const SyntheticOptions& options) {
  return synthetic_section_data(trainer_family(), options);
}

}  // namespace tailsim::synthetic
