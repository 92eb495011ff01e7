#include "synthetic/section_data.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "core/units.h"

namespace tailsim::synthetic {

using namespace windtunnel_data;

namespace {

// Angles in degrees throughout this file, as the seed prints them; SI at the end.
constexpr std::array<double, 6> kDeflections{-26.6, -20.0, -10.0, 0.0, 10.0, 14.2};

// Appendix D per deflection: section clalpha (1/deg), linear alpha range (deg), hinge
// chalpha (1/deg) and the section Ch at alpha = 0 (the scan's third hinge column, read as
// reference-facts §3 says). chdelta is not used: a run has one deflection.
struct AppendixD {
  double cl_alpha, linear_lo, linear_hi, ch_alpha, ch_at_zero;
};
constexpr std::array<AppendixD, 6> kBaselineD{{{0.0527, -12, 4, -0.00352, 0.0531},
                                               {0.0547, -12, 8, -0.00280, 0.0449},
                                               {0.0621, -15, 4, -0.00334, 0.0529},
                                               {0.0797, -15, 4, -0.00278, 0.0097},
                                               {0.0960, -12, 4, -0.00232, 0.0613},
                                               {0.0917, -12, 4, -0.00162, 0.0659}}};
constexpr std::array<AppendixD, 6> kLewiceD{{{0.0618, -2, 4, -0.00211, 0.0473},
                                             {0.0673, -2, 8, -0.00535, 0.0427},
                                             {0.0767, -4, 4, -0.01200, 0.0517},
                                             {0.0831, -6, 4, -0.00936, 0.0161},
                                             {0.0916, -8, 0, -0.00230, 0.0518},
                                             {0.0877, -8, 0, -0.00378, 0.0643}}};
constexpr std::size_t kZero = 3;  // index of de = 0
constexpr std::size_t kMinus20 = 1;
constexpr std::size_t kPlus14 = 5;

// Published features (seed §3.2.1; reference-facts §2).
constexpr double kLewiceMinus20StallAlpha = -4.32, kLewiceMinus20StallCl = -1.21;
constexpr double kLewiceMinus20RiseStart = -2.3;
constexpr double kLewicePlus14PeakAlpha = -14.0, kLewicePlus14PeakExcess = 0.05;
constexpr double kIceHingeRise = 0.02;
constexpr double kLowSpeedStallShift = 2.0;  // 60 kt stalls 2 deg higher (Baseline)

// Model choices (synthetic; docs/windtunnel-data.md says why each).
constexpr double kClAtZero = 0.0;         // Cl at alpha = 0, de = 0
constexpr double kFlapSaturation = 35.0;  // deg, flap lift ~ tanh(de / 35)
constexpr double kAbruptRiseWidth = 0.6;  // deg, S&C hinge rise
constexpr double kGradualRiseEnd = 2.0;   // deg past stall, LEWICE hinge rise complete
constexpr double kNeighbourGap = 0.65;    // deg: grid points this close to stall dropped
// Stall alpha moves by this per degree of elevator: LEWICE -8.2 at 0, -4.32 at -20.
constexpr double kStallPerDeflection = (kLewiceMinus20StallAlpha - -8.2) / -20.0;

enum class Rise { none, abrupt, gradual };

struct Shape {
  const char* name;
  const char* tag;
  const std::array<AppendixD, 6>& table;
  double stall_alpha, stall_cl;  // published, de = 0, 100 kt
  double post_drop, post_width;  // post-stall lift recovery and its alpha scale (deg)
  double positive_rounding;      // deg from the linear range's top to the positive stall
  double cd0;
  Rise rise;
  bool low_speed_shift;  // the 2-deg 60-kt shift; LEWICE shows "little" speed effect
};

// S&C uses LEWICE's Appendix D constants: the seed finds "little difference" between the
// two shapes and Appendix D lists only Baseline and LEWICE.
const std::array<Shape, 3> kShapes{{
    {"baseline", "baseline", kBaselineD, -18.6, -1.30, 0.35, 3.0, 5.0, 0.0090, Rise::none, true},
    {"S&C", "sc", kLewiceD, -8.2, -0.64, 0.15, 1.5, 4.0, 0.0200, Rise::abrupt, false},
    {"LEWICE", "lewice", kLewiceD, -8.2, -0.60, 0.12, 3.0, 4.0, 0.0250, Rise::gradual, false},
}};

double flap(double de) { return kFlapSaturation * std::tanh(de / kFlapSaturation); }

double smoothstep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

double stall_alpha(const Shape& s, double de) { return s.stall_alpha + kStallPerDeflection * de; }

// Share of the linear extrapolation a*d that the rounding gives up by the stall:
// Cl_s = Cl_lin(alpha_s) + f*a*d, with the rounding exponent n = 1/(1 - f).
double rounding_share(const Shape& s) {
  const AppendixD& d = s.table[kZero];
  const double span = d.linear_lo - s.stall_alpha;
  return (s.stall_cl - kClAtZero - d.cl_alpha * s.stall_alpha) / (d.cl_alpha * span);
}

// Flap lift per degree of tanh-saturated deflection, from LEWICE's stall at de = -20.
double flap_lift_slope() {
  const Shape& s = kShapes[2];
  const AppendixD& d = s.table[kMinus20];
  const double span = d.linear_lo - kLewiceMinus20StallAlpha;
  const double cl0 = kLewiceMinus20StallCl - d.cl_alpha * kLewiceMinus20StallAlpha -
                     rounding_share(s) * d.cl_alpha * span;
  return (cl0 - kClAtZero) / flap(kDeflections[kMinus20]);
}

struct RunModel {
  const Shape* shape;
  AppendixD d;
  double de, cl0, n, f;
  double lo, hi, alpha_s, alpha_sp;    // linear range and the two stalls (deg)
  double hinge_end, rise_start, rise;  // hinge linear down to hinge_end; the ice rise
};

RunModel run_model(const Shape& s, std::size_t i, bool low_speed, double hinge_rise) {
  RunModel m{};
  m.shape = &s;
  m.d = s.table[i];
  m.de = kDeflections[i];
  const double shift = low_speed && s.low_speed_shift ? kLowSpeedStallShift : 0.0;
  m.cl0 = kClAtZero + flap_lift_slope() * flap(m.de);
  m.f = rounding_share(s);
  m.n = 1.0 / (1.0 - m.f);
  m.lo = m.d.linear_lo + shift;
  m.hi = m.d.linear_hi - shift;
  m.alpha_s = stall_alpha(s, m.de) + shift;
  m.alpha_sp = m.hi + s.positive_rounding;
  if (!(m.alpha_s < m.lo) || !(m.f > 0.0 && m.f < 1.0)) {
    throw std::logic_error(
        fmt::format("synthetic section model infeasible for {} at {} deg", s.name, m.de));
  }
  switch (s.rise) {
    case Rise::none: m.hinge_end = m.alpha_s; break;
    case Rise::abrupt:
      m.hinge_end = m.alpha_s - kAbruptRiseWidth;
      m.rise_start = m.alpha_s;
      break;
    case Rise::gradual:
      m.hinge_end = m.alpha_s - kGradualRiseEnd;
      // Starts this far before stall (LEWICE, de = -20), never inside the linear range.
      m.rise_start =
          std::min(m.alpha_s + (kLewiceMinus20RiseStart - kLewiceMinus20StallAlpha), m.lo);
      break;
  }
  if (s.rise != Rise::none) {
    // 0.02 up to de = 0, growing linearly to the de = +14.2 size: the seed finds the rise
    // "greater for positive deflection".
    m.rise =
        kIceHingeRise + std::max(0.0, m.de) / kDeflections[kPlus14] * (hinge_rise - kIceHingeRise);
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
  return 0.01 - 0.0075 * flap(m.de) + 0.06 * separation(m, alpha);
}

// The alpha argument of the hinge line: alpha, flattening over `relax` deg past hinge_end.
double hinge_alpha(double alpha, double hinge_end, double relax) {
  if (alpha >= hinge_end) return alpha;
  return hinge_end - relax * (1.0 - std::exp(-(hinge_end - alpha) / relax));
}

double hinge(const RunModel& m, double alpha, double relax) {
  double ch = m.d.ch_at_zero + m.d.ch_alpha * hinge_alpha(alpha, m.hinge_end, relax);
  if (m.shape->rise != Rise::none) {
    ch += m.rise * smoothstep((m.rise_start - alpha) / (m.rise_start - m.hinge_end));
  }
  return ch;
}

// Past its hinge break LEWICE's Ch flattens while clean Ch keeps rising, so the excess
// over clean at de = +14.2 peaks where the slopes meet: ch_L*exp(-(end - alpha)/relax) =
// ch_B. That fixes `relax` from the published peak alpha; the rise size then follows
// from the published peak excess.
struct HingeConstants {
  double relax, rise_plus14;
};

HingeConstants hinge_constants() {
  const AppendixD& lewice = kLewiceD[kPlus14];
  const AppendixD& clean = kBaselineD[kPlus14];
  const double end = stall_alpha(kShapes[2], kDeflections[kPlus14]) - kGradualRiseEnd;
  const double relax = (end - kLewicePlus14PeakAlpha) / std::log(lewice.ch_alpha / clean.ch_alpha);
  const double lewice_alpha = hinge_alpha(kLewicePlus14PeakAlpha, end, relax);
  const double rise = kLewicePlus14PeakExcess - (lewice.ch_at_zero - clean.ch_at_zero) -
                      lewice.ch_alpha * lewice_alpha + clean.ch_alpha * kLewicePlus14PeakAlpha;
  return {relax, rise};
}

// -24 .. +12 deg in 1-deg steps, plus the stall (dropping grid points within
// kNeighbourGap of it, as a tunnel run spaces points near stall) and the hinge-rise start.
std::vector<double> alpha_grid(const RunModel& m) {
  std::vector<double> grid;
  for (int a = -24; a <= 12; ++a) {
    if (std::abs(a - m.alpha_s) >= kNeighbourGap) grid.push_back(a);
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

}  // namespace

SectionDataSet synthetic_osu_twin_otter(const SyntheticOptions& options) {
  const HingeConstants hc = hinge_constants();
  std::mt19937_64 engine(options.seed);
  const double noise = options.noise ? 1.0 : 0.0;
  Provenance provenance;
  provenance.source =
      "SYNTHETIC data reproducing the published features of the OSU Twin Otter tailplane "
      "tests (Hiltner 1998 sec. 3.2 and Appendix D); not measured";
  provenance.date = "2026-12-12";
  provenance.synthetic = true;
  // The path is where model 1 was first written (now synthetic/section_data.cpp); it stays
  // so that the shipped data set regenerates byte for byte. A new model gets a new number.
  provenance.generator =
      "tailsim_generate_section_data (windtunnel_data/synthetic_section_data.cpp) model 1";
  provenance.seed = options.seed;

  SectionDataSet data;
  data.title = "SYNTHETIC OSU 7x10 Twin Otter tailplane section 1: Baseline, S&C, LEWICE";
  struct Speed {
    int knots;
    double reynolds;
    bool low;
  };
  for (const Speed& v : {Speed{100, 4.8e6, false}, Speed{60, 2.7e6, true}}) {
    for (const Shape& s : kShapes) {
      for (std::size_t i = 0; i < kDeflections.size(); ++i) {
        const RunModel m = run_model(s, i, v.low, hc.rise_plus14);
        SectionRun r;
        r.id = run_id(s, v.knots, m.de);
        r.facility = "OSU 7x10 LSWT";
        r.section = "section1";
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

}  // namespace tailsim::synthetic
