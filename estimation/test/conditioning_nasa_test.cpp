// Conditioning on the real NASA Twin Otter flight data (../shared/data/nasa-twin-otter,
// Morelli's SIDPAC V2.0 examples): force and moment coefficients against the files' own
// CX..Cn columns. Figures are printed so a run documents them (docs/conditioning.md).

#include "core/units.h"
#include "estimation/data_compatibility.h"
#include "estimation/force_moment_coefficients.h"
#include "estimation/smoothing.h"
#include "flight_data/read_maneuver.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

using namespace tailsim;
using namespace tailsim::estimation;

namespace {

flight_data::Maneuver load(const std::string& stem) {
  return flight_data::read_maneuvers(std::string(TAILSIM_NASA_DATA_DIR) + "/" + stem + ".csv")
      .front();
}

struct Difference {
  double rms, mean, rms_about_mean, file_rms;
};

Difference difference(const std::vector<double>& mine, std::span<const double> file) {
  const double n = static_cast<double>(mine.size());
  double sum = 0.0, sum2 = 0.0, file2 = 0.0;
  for (std::size_t i = 0; i < mine.size(); ++i) {
    const double d = mine[i] - file[i];
    sum += d;
    sum2 += d * d;
    file2 += file[i] * file[i];
  }
  const double mean = sum / n;
  return {std::sqrt(sum2 / n), mean, std::sqrt(std::max(0.0, sum2 / n - mean * mean)),
          std::sqrt(file2 / n)};
}

const char* const kNames[] = {"CX", "CY", "CZ", "Cl", "Cm", "Cn"};

std::map<std::string, Difference> compare(const flight_data::Maneuver& m,
                                          const ForceMomentCoefficients& c, const char* label) {
  const std::vector<double>* mine[] = {&c.CX, &c.CY, &c.CZ, &c.Cl, &c.Cm, &c.Cn};
  std::map<std::string, Difference> out;
  std::printf("%s, %s:\n", m.metadata().source_file.c_str(), label);
  for (int k = 0; k < 6; ++k) {
    const Difference d = difference(*mine[k], m.values(kNames[k]));
    out[kNames[k]] = d;
    std::printf("  %s  rms diff %9.3g  mean %10.3g  rms about mean %9.3g  (file rms %.3g)\n",
                kNames[k], d.rms, d.mean, d.rms_about_mean, d.file_rms);
  }
  return out;
}

}  // namespace

// Every file holds SIDPAC's pdot, qdot, rdot. The coefficients that reproduce the files'
// columns do so to the files' printed digits (6 significant digits in every input, so
// ~1e-5 relative); the tolerance 1e-3 x the column's RMS still fails for a missing Ixz
// or gyroscopic term (Ixz / Ixx = 0.054 on the Twin Otter).
TEST_CASE("Force and moment coefficients reproduce the NASA files' columns",
          "[nasa][coefficients]") {
  struct Expect {
    const char* stem;
    std::vector<std::string> exact;  ///< columns reproduced to the printed digits
    bool cx_net_of_thrust;           ///< the file's CX is total minus CT
  };
  const Expect files[] = {
      {"totter_f1_017_data", {"CZ", "Cl", "Cn"}, true},
      {"totter_f1_014_data", {"CZ", "Cl", "Cn"}, true},
      {"totter_demo_data", {"CY", "Cl", "Cm", "Cn"}, false},
      {"totter_lon_020213f1_017", {"CY", "Cl", "Cm", "Cn"}, true},
      {"totter_pred_data", {"CY", "Cl", "Cm", "Cn"}, true},
      {"oe_lon_demo_data", {"CY"}, false},
  };
  for (const auto& f : files) {
    const auto m = load(f.stem);
    const auto c = force_moment_coefficients(m);
    REQUIRE(c.rate_derivatives_measured);
    auto d = compare(m, c, "with the files' pdot qdot rdot");
    for (const auto& name : f.exact) {
      INFO(f.stem << " " << name);
      CHECK(d[name].rms < 1e-3 * d[name].file_rms);
    }
    std::vector<double> net(c.CX);
    const auto ct = m.values("CT");
    for (std::size_t i = 0; i < net.size(); ++i) net[i] -= ct[i];
    const Difference n = difference(net, m.values("CX"));
    std::printf("  CX - CT  rms diff %9.3g  mean %10.3g  rms about mean %9.3g\n", n.rms, n.mean,
                n.rms_about_mean);
    if (f.cx_net_of_thrust) {
      INFO(f.stem << " CX - CT");
      CHECK(n.rms < 1e-3 * d["CX"].file_rms);
    }

    // The files' rate derivatives against the Wiener-smoothed derivative of the rates.
    for (const auto& [rate, dot] : {std::pair{"p", "pdot"}, {"q", "qdot"}, {"r", "rdot"}}) {
      const auto s = fourier_smooth(m.values(rate), m.sample_interval_s(), rate);
      const Difference dd = difference(s.signal.derivative, m.values(dot));
      std::printf(
          "  %s vs smoothed d%s/dt: rms diff %.3g rad/s2 (file rms %.3g), cut-off %.2f Hz\n", dot,
          rate, dd.rms, dd.file_rms, s.cutoff_hz);
    }
    compare(m, force_moment_coefficients(m, {.differentiate_rates = true}),
            "with tailsim's own smoothed rate derivatives");
  }
}

// Flight-path reconstruction on two maneuvers. The angle residuals must be at sensor
// level: vanes and vertical gyro resolve 0.01..0.05 deg, boom motion and unmodelled wind
// add a few hundredths; 0.2 deg is where a wrong sign, a missing gravity term or a
// divergent integration would show at once (degrees). V: 0.14 ft/s on the calm
// longitudinal demo, 1.1 ft/s on f1_017, whose rudder 2-1-1 and aileron doublets at
// 242 ft/s see gusts the inertial integration cannot (the measured V holds the wind);
// bound 1.5 ft/s. psi is reported only (see below).
TEST_CASE("Flight-path reconstruction on the NASA maneuvers", "[nasa][compatibility]") {
  // Scale factors only on the excited channels: beta and phi on the lateral f1_017,
  // alpha and theta on the longitudinal demo maneuver. The files' heading is poor (in
  // f1_017 it jumps by 10 deg within a second of steady flight), but the channel
  // weighting gives it little weight and without it r_bias and ay_bias trade off
  // (u b_r against b_ay) to absurd values (0.3 g, 2.5 deg/s on the demo), so it is kept;
  // its residual is reported, not bounded.
  const std::pair<const char*, CompatibilityOptions> runs[] = {
      {"totter_f1_017_data", {.alpha_scale = false, .theta_scale = false}},
      {"totter_demo_data", {.beta_scale = false, .phi_scale = false}}};
  for (const auto& [stem, options] : runs) {
    const auto m = load(stem);
    const CompatibilityResult r = reconstruct_flight_path(m, options);
    std::printf("%s: %s (%s)\n", stem, to_string(r.status), r.reason.c_str());
    for (const auto& e : r.estimates) {
      const bool angle_rate = e.name == "p_bias" || e.name == "q_bias" || e.name == "r_bias";
      const bool accel = e.name == "ax_bias" || e.name == "ay_bias" || e.name == "az_bias";
      const bool angle = e.name == "phi0" || e.name == "theta0" || e.name == "psi0";
      const bool speed = e.name == "u0" || e.name == "v0" || e.name == "w0";
      const double to = angle_rate || angle ? 1.0 / units::kDegree
                        : accel             ? 1.0 / units::kStandardGravity
                        : speed             ? 1.0 / units::kFoot
                                            : 1.0;
      const char* unit = angle_rate ? "deg/s" : angle ? "deg" : accel ? "g" : speed ? "ft/s" : "";
      std::printf("  %-12s %12.5g +- %9.3g %s\n", e.name.c_str(), e.value * to, e.std_error * to,
                  unit);
    }
    for (const auto& f : r.residuals) {
      const bool v = f.channel == "V";
      std::printf("  residual RMS %-6s %.4g %s\n", f.channel.c_str(),
                  f.rms / (v ? units::kFoot : units::kDegree), v ? "ft/s" : "deg");
    }
    INFO(stem << ": " << r.reason);
    CHECK(r.status == CompatibilityStatus::converged);
    for (const auto& f : r.residuals) {
      INFO(f.channel);
      if (f.channel == "V") CHECK(f.rms < 1.5 * units::kFoot);
      if (f.channel != "V" && f.channel != "psi") CHECK(f.rms < 0.2 * units::kDegree);
    }
  }
}

// Issue 25: SIDPAC's dcmp setup on totter_demo_data against SIDPAC's own run (tailsim's
// sign convention, true = measured − bias): az bias +0.0005 (±0.0017) m/s², k_theta
// −0.0002 (±0.0048), q bias −1.6e-6 rad/s, k_alpha −0.0006. Each within 1σ: SIDPAC's σ
// where it was given, else tailsim's stderr (which matches SIDPAC's to 3 % where both are
// known). Measured (docs/conditioning.md): z −0.24, 0.01, 0.02, 0.14; held at the raw first
// sample instead of the smoothed one, az was −2.2σ away.
TEST_CASE("SIDPAC's data-compatibility setup on totter_demo_data", "[nasa][compatibility]") {
  const auto m = load("totter_demo_data");
  const CompatibilityResult r = reconstruct_flight_path(m, sidpac_setup(m));
  REQUIRE(r.status == CompatibilityStatus::converged);
  struct Dcmp {
    const char* name;
    double value;
    double sigma;  // SIDPAC's; 0: not given
  };
  for (const Dcmp d : {Dcmp{"az_bias", 0.0005, 0.0017}, Dcmp{"theta_scale", -0.0002, 0.0048},
                       Dcmp{"q_bias", -1.6e-6, 0.0}, Dcmp{"alpha_scale", -0.0006, 0.0}}) {
    const auto e = std::find_if(r.estimates.begin(), r.estimates.end(),
                                [&](const auto& x) { return x.name == d.name; });
    REQUIRE(e != r.estimates.end());
    const double sigma = d.sigma > 0.0 ? d.sigma : e->std_error;
    const double z = (e->value - d.value) / sigma;
    std::printf("dcmp %-12s tailsim --setup sidpac %10.3g (%8.2g)  SIDPAC %10.3g  z %5.2f\n",
                d.name, e->value, e->std_error, d.value, z);
    CHECK(std::abs(z) < 1.0);
    if (d.sigma > 0.0) CHECK(e->std_error == Approx(d.sigma).epsilon(0.1));
  }
  // Only V, alpha, theta fitted; the initial state is not an estimate.
  CHECK(r.residuals.size() == 3);
  for (const auto& e : r.estimates) CHECK(e.name.find('0') == std::string::npos);
}
