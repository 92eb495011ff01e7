// Campaign estimation (app/campaign_estimation.h) against an independent truth: synthetic
// equation-error records written here from known nonlinear-in-α derivatives (random smooth
// states and controls over several α ranges, coefficients = truth + white noise), then the
// recovered totals compared with the truth at the breakpoints, and a candidate built from
// them checked against the simulator's build-up.
#include "workflows/campaign_estimation.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "core/input_error.h"
#include "core/units.h"
#include "database_builder/database_build.h"
#include "simulator/aero_buildup.h"
#include "workflows/build_campaign.h"

using namespace tailsim;
using flight_data::Maneuver;
using units::kDegree;

namespace {

// Truth polynomials in α (rad): c0 + c1 α + c2 α² + c3 α³. Twin-Otter-like magnitudes
// (reference_totals.csv), curved so that a linear-in-α model would not do.
using Poly = std::array<double, 4>;
double eval(const Poly& c, double a) { return c[0] + a * (c[1] + a * (c[2] + a * c[3])); }

struct Truth {
  std::map<std::string, Poly> d;  // totals column name -> polynomial (flap 0, CT 0)

  Truth() {
    d["CX0"] = {-0.049, 0.28, 1.6, -1.0};
    d["CZ0"] = {-0.05, -5.2, 2.0, 6.0};  // at elevator 0
    d["Cm0"] = {0.02, -0.6, 1.0, -2.0};  // at elevator 0
    d["CZq"] = {-20.0, 10.0, -30.0, 0.0};
    d["Cmq"] = {-34.0, 20.0, 40.0, 0.0};
    d["CZde"] = {-0.61, 0.3, -1.0, 0.0};
    d["Cmde"] = {-1.74, 0.5, 2.0, 0.0};
    d["CYbeta"] = {-0.6, -0.5, 1.0, 0.0};
    d["CYp"] = {-0.1, 0.5, 0.0, 0.0};
    d["CYr"] = {0.4, 0.0, 0.3, 0.0};
    d["CYda"] = {0.0, 0.05, 0.0, 0.0};
    d["CYdr"] = {0.15, -0.2, 0.0, 0.0};
    d["Clbeta"] = {-0.1, -0.3, 0.5, 0.0};
    d["Clp"] = {-0.5, 0.4, -1.0, 0.0};
    d["Clr"] = {0.06, 0.8, 0.0, 0.0};
    d["Clda"] = {-0.16, 0.0, 0.1, 0.0};
    d["Cldr"] = {0.009, 0.02, 0.0, 0.0};
    d["Cnbeta"] = {0.07, 0.05, -0.3, 0.0};
    d["Cnp"] = {-0.03, -0.5, 0.0, 0.0};
    d["Cnr"] = {-0.2, 0.1, -0.5, 0.0};
    d["Cnda"] = {-0.01, 0.05, 0.0, 0.0};
    d["Cndr"] = {-0.11, 0.0, 0.1, 0.0};
  }

  // A derivative or zero term at (α, flap, CT); configuration effects are simple shifts.
  double at(const std::string& name, double a, double flap, double ct) const {
    const double f = flap / (10.0 * kDegree);
    double v = eval(d.at(name), a);
    if (name == "CX0") v += ct + 0.02 * f;  // measured CX holds the thrust, CT = T/(qbar S)
    if (name == "CZ0") v += -0.3 * f - 0.2 * ct;
    if (name == "Cm0") v += -0.05 * f + 0.1 * ct;
    if (name == "Cmde") v *= 1.0 + ct;
    return v;
  }
};

constexpr double kRate = 50.0;          // Hz
constexpr std::size_t kSamples = 1000;  // 20 s per maneuver
// White-noise standard deviations of the coefficients (equation error).
constexpr double kNoiseCX = 0.002, kNoiseCZ = 0.01, kNoiseCm = 0.003;
constexpr double kNoiseCY = 0.002, kNoiseCl = 5e-4, kNoiseCn = 5e-4;

// A random smooth signal: four sines, 0.1 .. 1.5 Hz, random phases, standard deviation `amp`.
std::vector<double> smooth(std::mt19937& rng, double amp) {
  std::uniform_real_distribution<double> freq(0.1, 1.5), phase(0.0, 2.0 * M_PI);
  std::array<double, 4> f{}, p{};
  for (std::size_t k = 0; k < 4; ++k) f[k] = freq(rng), p[k] = phase(rng);
  std::vector<double> x(kSamples);
  const double a = amp * std::sqrt(2.0 / 4.0);
  for (std::size_t i = 0; i < kSamples; ++i) {
    const double t = static_cast<double>(i) / kRate;
    for (std::size_t k = 0; k < 4; ++k) x[i] += a * std::sin(2.0 * M_PI * f[k] * t + p[k]);
  }
  return x;
}

// `down_factor` scales the elevator's effect at trailing-edge-down deflections (de > 0) in
// CZ and Cm, as a tail whose effectiveness differs by side; `elevator_mean` is where the
// elevator's random motion (3 deg rms) is centred.
Maneuver synthetic(std::mt19937& rng, const Truth& truth, double flap, double ct, double alpha0,
                   const std::string& id, bool with_flap = true, double down_factor = 1.0,
                   double elevator_mean = -2.0 * kDegree) {
  std::normal_distribution<double> white(0.0, 1.0);
  auto alpha = smooth(rng, 0.9 * kDegree);
  for (auto& a : alpha) a += alpha0;
  const auto beta = smooth(rng, 4.0 * kDegree), phat = smooth(rng, 0.02), qhat = smooth(rng, 0.01),
             rhat = smooth(rng, 0.01);
  auto elevator = smooth(rng, 3.0 * kDegree);
  for (auto& e : elevator) e += elevator_mean;
  const auto aileron = smooth(rng, 5.0 * kDegree), rudder = smooth(rng, 5.0 * kDegree);
  std::vector<double> t(kSamples), cx(kSamples), cy(kSamples), cz(kSamples), cl(kSamples),
      cm(kSamples), cn(kSamples);
  for (std::size_t i = 0; i < kSamples; ++i) {
    t[i] = static_cast<double>(i) / kRate;
    const double a = alpha[i];
    const auto T = [&](const char* n) { return truth.at(n, a, flap, ct); };
    cx[i] = T("CX0") + kNoiseCX * white(rng);
    const double de = std::min(elevator[i], 0.0) + down_factor * std::max(elevator[i], 0.0);
    cz[i] = T("CZ0") + T("CZq") * qhat[i] + T("CZde") * de + kNoiseCZ * white(rng);
    cm[i] = T("Cm0") + T("Cmq") * qhat[i] + T("Cmde") * de + kNoiseCm * white(rng);
    const auto lateral = [&](const std::string& c) {
      const auto D = [&](const char* d) { return T(std::string(c).append(d).c_str()); };
      return D("beta") * beta[i] + D("p") * phat[i] + D("r") * rhat[i] + D("da") * aileron[i] +
             D("dr") * rudder[i];
    };
    cy[i] = lateral("CY") + kNoiseCY * white(rng);
    cl[i] = lateral("Cl") + kNoiseCl * white(rng);
    cn[i] = lateral("Cn") + kNoiseCn * white(rng);
  }
  flight_data::Metadata meta;
  meta.source_file = std::string(id).append(".csv");
  meta.maneuver_id = id;
  if (with_flap) meta.configuration.flap_rad = flap;
  meta.configuration.thrust_coefficient = ct;
  meta.configuration.ice = IceState::clean;
  const auto rad = units::parse("rad"), one = units::parse("1"), s = units::parse("s");
  return Maneuver(meta, {{"t", s, t},
                         {"alpha", rad, alpha},
                         {"beta", rad, beta},
                         {"phat", one, phat},
                         {"qhat", one, qhat},
                         {"rhat", one, rhat},
                         {"elevator", rad, elevator},
                         {"aileron", rad, aileron},
                         {"rudder", rad, rudder},
                         {"CX", one, cx},
                         {"CY", one, cy},
                         {"CZ", one, cz},
                         {"Cl", one, cl},
                         {"Cm", one, cm},
                         {"Cn", one, cn}});
}

const std::vector<double> kFlaps = {0.0, 10.0 * kDegree};
const std::vector<double> kThrust = {0.0, 0.07};

// Eight maneuvers per configuration at trim α −2° .. 12° (each spreads ±0.9° rms).
std::vector<Maneuver> campaign(unsigned seed, const Truth& truth) {
  std::mt19937 rng(seed);
  std::vector<Maneuver> all;
  for (const double flap : kFlaps)
    for (const double ct : kThrust)
      for (int k = 0; k < 8; ++k)
        all.push_back(synthetic(rng, truth, flap, ct, (-2.0 + 2.0 * k) * kDegree,
                                std::string("m").append(std::to_string(all.size()))));
  return all;
}

// The truth of every totals column at a point (α, δe_ref) of a configuration.
std::map<std::string, double> truth_totals(const Truth& truth, double a, double de, double flap,
                                           double ct) {
  std::map<std::string, double> v;
  for (const auto& [name, poly] : truth.d) v[name] = truth.at(name, a, flap, ct);
  v["CX"] = v["CX0"];
  v["CZ"] = v["CZ0"] + v["CZde"] * de;
  v["Cm"] = v["Cm0"] + v["Cmde"] * de;
  return v;
}

// (estimate - truth) / σ of every column at every fitted breakpoint.
std::map<std::string, std::vector<double>> normalised_errors(
    const database_builder::EstimatedTotals& totals, const Truth& truth) {
  std::map<std::string, std::vector<double>> z;
  for (const auto& c : totals.configurations)
    for (const auto& p : c.points) {
      if (p.alpha < c.alpha_min || p.alpha > c.alpha_max) continue;
      const auto want = truth_totals(truth, p.alpha, p.elevator, c.flap, c.thrust_coefficient);
      const auto& l = p.lateral;
      const std::map<std::string, database_builder::Estimate> got = {{"CX", p.cx},
                                                                     {"CZ", p.cz},
                                                                     {"Cm", p.cm},
                                                                     {"CZq", p.cz_q},
                                                                     {"Cmq", p.cm_q},
                                                                     {"CZde", p.cz_elevator},
                                                                     {"Cmde", p.cm_elevator},
                                                                     {"CYbeta", l.cy_beta},
                                                                     {"CYp", l.cy_p},
                                                                     {"CYr", l.cy_r},
                                                                     {"CYda", l.cy_aileron},
                                                                     {"CYdr", l.cy_rudder},
                                                                     {"Clbeta", l.cl_beta},
                                                                     {"Clp", l.cl_p},
                                                                     {"Clr", l.cl_r},
                                                                     {"Clda", l.cl_aileron},
                                                                     {"Cldr", l.cl_rudder},
                                                                     {"Cnbeta", l.cn_beta},
                                                                     {"Cnp", l.cn_p},
                                                                     {"Cnr", l.cn_r},
                                                                     {"Cnda", l.cn_aileron},
                                                                     {"Cndr", l.cn_rudder}};
      for (const auto& [name, e] : got) {
        REQUIRE(e.std_error > 0.0);
        z[name].push_back((e.value - want.at(name)) / e.std_error);
      }
    }
  return z;
}

}  // namespace

TEST_CASE("campaign totals recover a nonlinear-in-alpha truth within 3 sigma", "[campaign]") {
  const Truth truth;
  const auto result = workflows::estimate_campaign_totals(campaign(1, truth));
  const auto& totals = result.totals;
  REQUIRE(totals.configurations.size() == 4);
  CHECK(totals.cx_includes_thrust);
  for (const auto& c : totals.configurations) {
    // Bins centred on −2° .. 12°: the fitted range spans most of it.
    CHECK(c.alpha_min < 0.0);
    CHECK(c.alpha_max > 10.0 * kDegree);
    // δe_ref: the maneuvers' elevator is −2° ± 3° whatever α, so the reference is −2° up
    // to sampling scatter: 3° / sqrt(~30 independent cycles) ≈ 0.5° at the range's ends.
    for (const auto& p : c.points) CHECK(std::abs(p.elevator / kDegree + 2.0) < 0.5);
  }
  const auto z = normalised_errors(totals, truth);
  std::size_t points = 0;
  for (const auto& [name, errors] : z) {
    double worst = 0.0;
    for (const double e : errors) worst = std::max(worst, std::abs(e));
    std::printf("recovery %-7s max |error|/sigma %.2f over %zu breakpoints\n", name.c_str(), worst,
                errors.size());
    // 3 sigma: the brief's bar; the errors of one table at neighbouring breakpoints are
    // strongly correlated (3 or 4 polynomial coefficients per configuration), so about
    // 80 independent normal draws are behind all the tables together.
    CHECK(worst < 3.0);
    points += errors.size();
  }
  CHECK(points >= 22 * 4 * 6);
}

TEST_CASE("campaign totals' standard errors match the scatter over seeds", "[campaign]") {
  const Truth truth;
  std::map<std::string, std::vector<double>> all;
  for (const unsigned seed : {11u, 12u, 13u, 14u}) {
    const auto z =
        normalised_errors(workflows::estimate_campaign_totals(campaign(seed, truth)).totals, truth);
    for (const auto& [name, e] : z) all[name].insert(all[name].end(), e.begin(), e.end());
  }
  for (const auto& [name, e] : all) {
    double s = 0.0;
    for (const double x : e) s += x * x;
    const double rms = std::sqrt(s / static_cast<double>(e.size()));
    std::printf("scatter %-7s rms(error/sigma) %.2f over %zu points (4 seeds)\n", name.c_str(), rms,
                e.size());
    // Within a factor of 2 of the scatter (the brief); rms of ~16 effectively independent
    // unit normals lies in [0.5, 2] with probability far above 99 %.
    CHECK(rms > 0.5);
    CHECK(rms < 2.0);
  }
}

TEST_CASE("a candidate built from campaign totals gives back the totals", "[campaign]") {
  const Truth truth;
  const auto totals = workflows::estimate_campaign_totals(campaign(1, truth)).totals;
  auto campaign_file =
      workflows::read_campaign(std::string(TAILSIM_SOURCE_DIR) + "/data/campaigns/twin_otter.toml");
  campaign_file.inputs.totals = totals;
  const AeroDatabase db = database_builder::build_database(campaign_file.inputs).database;
  constexpr double kSpeed = 60.0, kDensity = 1.0;
  const double qbar = 0.5 * kDensity * kSpeed * kSpeed, qs = qbar * db.wing().area;
  int points = 0;
  double worst = 0.0;
  for (const auto& c : totals.configurations)
    for (const auto& p : c.points) {
      if (p.alpha < c.alpha_min || p.alpha > c.alpha_max) continue;
      const simulator::FlightCondition<double> f{kSpeed, p.alpha, 0.0, 0.0, 0.0, 0.0, qbar};
      const simulator::ControlSurfaces<double> u{p.elevator, 0.0, 0.0};
      const simulator::AeroConfiguration<double> k{c.flap, c.thrust_coefficient, IceState::clean};
      const double eps = db.downwash().epsilon(p.alpha, c.flap, c.thrust_coefficient, kSpeed);
      const auto out = simulator::aero_buildup(db, f, u, k, eps);
      // The build-up's aerodynamic CX excludes the thrust; the measured totals hold it.
      const double cx = (out.wrench.force.x() - out.thrust) / qs + c.thrust_coefficient;
      const double cz = out.wrench.force.z() / qs;
      const double cm = out.wrench.moment.y() / (qs * db.wing().chord);
      // Relative to the total or 1 (the tail's share is of order 0.1 .. 1); 1e-9 is the
      // builder's invariant (docs/database-build.md).
      for (const auto& [got, want] :
           {std::pair{cx, p.cx.value}, {cz, p.cz.value}, {cm, p.cm.value}}) {
        const double rel = std::abs(got - want) / std::max(std::abs(want), 1.0);
        worst = std::max(worst, rel);
        CHECK(rel < 1e-9);
      }
      ++points;
    }
  std::printf("build invariant on estimated totals: max relative error %.3g over %d points\n",
              worst, points);
  CHECK(points >= 4 * 6);
}

TEST_CASE("campaign estimation names the file and the missing configuration key", "[campaign]") {
  const Truth truth;
  std::mt19937 rng(3);
  const std::vector<Maneuver> ms = {synthetic(rng, truth, 0.0, 0.0, 0.0, "noflap", false)};
  try {
    workflows::estimate_campaign_totals(ms);
    FAIL("no error");
  } catch (const InputError& e) {
    const std::string what = e.what();
    CHECK(what.find("noflap.csv") != std::string::npos);
    CHECK(what.find("te_flap") != std::string::npos);
  }
}

TEST_CASE("records without coefficient columns are conditioned from the motion", "[campaign]") {
  // The same records with CX..Cn replaced by the accelerations and angular accelerations
  // that produce them (p = q = r = 0 and Ixz = 0, so ax = CX qbar S/m, pdot = Cl qbar S b/Ixx,
  // ...): force_moment_coefficients must give the coefficients back, hence the same totals.
  const Truth truth;
  const auto direct = campaign(5, truth);
  constexpr double kQbar = 1800.0, kMass = 4500.0, kIxx = 26000.0, kIyy = 33000.0, kIzz = 48000.0;
  const flight_data::ReferenceGeometry geometry{39.0, 19.8, 1.98};
  std::vector<Maneuver> motion;
  for (const auto& m : direct) {
    auto meta = m.metadata();
    meta.mass_properties = flight_data::MassProperties{kMass, kIxx, kIyy, kIzz, 0.0, {}};
    meta.reference_geometry = geometry;
    std::vector<flight_data::Channel> channels;
    const auto one = units::parse("1"), acc = units::parse("m/s2"), rate = units::parse("rad/s"),
               rate2 = units::parse("rad/s2"), pa = units::parse("Pa");
    const auto scaled = [&](const char* c, double k) {
      std::vector<double> v(m.values(c).begin(), m.values(c).end());
      for (auto& x : v) x *= k;
      return v;
    };
    const double qs = kQbar * geometry.area_m2;
    for (const auto& c : m.channels())
      if (c.name.size() > 2 || c.name == "t") channels.push_back(c);  // drops CX .. Cn
    const std::vector<double> zero(m.samples(), 0.0), qbar(m.samples(), kQbar);
    channels.push_back({"ax", acc, scaled("CX", qs / kMass)});
    channels.push_back({"ay", acc, scaled("CY", qs / kMass)});
    channels.push_back({"az", acc, scaled("CZ", qs / kMass)});
    channels.push_back({"pdot", rate2, scaled("Cl", qs * geometry.span_m / kIxx)});
    channels.push_back({"qdot", rate2, scaled("Cm", qs * geometry.chord_m / kIyy)});
    channels.push_back({"rdot", rate2, scaled("Cn", qs * geometry.span_m / kIzz)});
    for (const char* c : {"p", "q", "r"}) channels.push_back({c, rate, zero});
    channels.push_back({"qbar", pa, qbar});
    motion.emplace_back(meta, std::move(channels));
  }
  REQUIRE_FALSE(motion.front().has("CX"));
  const auto a = workflows::estimate_campaign_totals(direct).totals;
  const auto b = workflows::estimate_campaign_totals(motion).totals;
  REQUIRE(a.configurations.size() == b.configurations.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < a.configurations.size(); ++i)
    for (std::size_t j = 0; j < a.configurations[i].points.size(); ++j) {
      const auto& p = a.configurations[i].points[j];
      const auto& q = b.configurations[i].points[j];
      for (const auto& [x, y] : {std::pair{p.cx, q.cx},
                                 {p.cz, q.cz},
                                 {p.cm, q.cm},
                                 {p.cm_q, q.cm_q},
                                 {p.lateral.cl_p, q.lateral.cl_p},
                                 {p.lateral.cn_r, q.lateral.cn_r}}) {
        // Only rounding differs (scaling by k and back): far below the standard error.
        worst = std::max(worst, std::abs(x.value - y.value) / x.std_error);
        CHECK(std::abs(x.value - y.value) < 1e-6 * x.std_error);
      }
    }
  std::printf("conditioned from motion vs coefficient columns: max |diff|/sigma %.2g\n", worst);
}

namespace {

// What a local model describes: zero-terms linear in alpha, derivatives constant (it takes
// an alpha dependence of a derivative only when stepwise selects an interaction term).
Truth linear_truth() {
  Truth t;
  for (auto& [name, poly] : t.d) {
    poly[2] = poly[3] = 0.0;
    if (name != "CX0" && name != "CZ0" && name != "Cm0") poly[1] = 0.0;
  }
  return t;
}

// The point of a configuration at breakpoint alpha (rad).
const database_builder::TotalsAtAlpha& point_at(const database_builder::TotalsConfiguration& c,
                                                double alpha) {
  const auto p = std::find_if(c.points.begin(), c.points.end(),
                              [&](const auto& q) { return std::abs(q.alpha - alpha) < 1e-9; });
  REQUIRE(p != c.points.end());
  return *p;
}

}  // namespace

TEST_CASE("one speed's maneuvers get one local model over the covered alpha range", "[campaign]") {
  // Two maneuvers about alpha 0.5 deg (+-0.9 deg rms): fewer than four bins hold 50 samples,
  // so no curve fit; the local model is tabulated on the breakpoints enclosing the data.
  const Truth truth = linear_truth();
  std::mt19937 rng(11);
  std::vector<Maneuver> ms;
  for (int k = 0; k < 2; ++k)
    ms.push_back(synthetic(rng, truth, 0.0, 0.0, 0.5 * kDegree, "local" + std::to_string(k)));
  const auto result = workflows::estimate_campaign_totals(ms);
  REQUIRE(result.configurations.size() == 1);
  const auto& report = result.configurations.front();
  CHECK(report.local_model);
  const auto& c = result.totals.configurations.front();
  // The covered range and its enclosing breakpoints (every 2 deg).
  CHECK(report.covered_alpha_min < 0.0);
  CHECK(report.covered_alpha_max > 1.0 * kDegree);
  CHECK(c.alpha_min == Approx(std::floor(report.covered_alpha_min / (2 * kDegree)) * 2 * kDegree));
  CHECK(c.alpha_max == Approx(std::ceil(report.covered_alpha_max / (2 * kDegree)) * 2 * kDegree));
  // The reference elevator is the model's trim line: Cm = 0 along it, and its slope is
  // -Cm_alpha / Cm_de of the truth (hand: -(-0.6) / -1.74 = -0.345).
  const auto &p0 = point_at(c, 0.0), &p1 = point_at(c, 2.0 * kDegree);
  const double slope = (p1.elevator - p0.elevator) / (p1.alpha - p0.alpha);
  const double cma = truth.d.at("Cm0")[1], cmde = truth.d.at("Cmde")[0];
  CHECK(slope == Approx(-cma / cmde).epsilon(0.03));
  std::size_t checked = 0;
  for (const auto& p : c.points) {
    if (p.alpha < c.alpha_min || p.alpha > c.alpha_max) continue;
    CHECK(std::abs(p.cm.value) < 3.0 * p.cm.std_error + 1e-12);
    const auto want = truth_totals(truth, p.alpha, p.elevator, c.flap, c.thrust_coefficient);
    for (const auto& [name, e] : {std::pair{"CZ", p.cz},
                                  {"CZq", p.cz_q},
                                  {"Cmq", p.cm_q},
                                  {"CZde", p.cz_elevator},
                                  {"Cmde", p.cm_elevator},
                                  {"Clp", p.lateral.cl_p},
                                  {"Cnr", p.lateral.cn_r},
                                  {"Cnbeta", p.lateral.cn_beta},
                                  {"Clda", p.lateral.cl_aileron}}) {
      INFO(name << " at alpha " << p.alpha / kDegree << " deg: " << e.value << " +- " << e.std_error
                << ", truth " << want.at(name));
      CHECK(std::abs(e.value - want.at(name)) < 3.0 * e.std_error);
      ++checked;
    }
  }
  CHECK(checked >= 3 * 9);  // at least three breakpoints enclose the covered range
  // The elevator lies on both sides of zero (-2 deg +- 3 deg rms), so the slopes per side
  // are estimated; the truth has one slope, and both sides give it.
  for (const auto& p : c.points) {
    if (p.alpha < c.alpha_min || p.alpha > c.alpha_max) continue;
    REQUIRE(p.elevator_sides);
    const double want = truth.at("Cmde", p.alpha, c.flap, c.thrust_coefficient);
    for (const auto& e : {p.elevator_sides->cm_up, p.elevator_sides->cm_down}) {
      INFO("alpha " << p.alpha / kDegree << ": " << e.value << " +- " << e.std_error);
      CHECK(std::abs(e.value - want) < 3.0 * e.std_error);
    }
  }
}

namespace {

bool has_term(const workflows::ConfigurationEstimation& report, const std::string& channel,
              const std::string& term) {
  for (const auto& e : report.equations)
    if (e.channel == channel)
      for (const auto& t : e.bins.front().fit.terms)
        if (t.name == term) return true;
  return false;
}

}  // namespace

TEST_CASE("a local model tells the elevator's effectiveness per side of zero", "[campaign]") {
  // Truth: the trailing-edge-down elevator 30 % less effective than trailing edge up (CZ
  // and Cm). The delevator_other candidate enters, and each side's slope is its truth.
  // Four maneuvers: stepwise's PSE rule (sigma_max the response variance, which qhat's
  // motion makes large here) lets a term in when it lowers the residual sum of squares by
  // more than that variance; over two maneuvers this difference falls just short.
  const Truth truth = linear_truth();
  std::mt19937 rng(12);
  std::vector<Maneuver> ms;
  for (int k = 0; k < 4; ++k)
    ms.push_back(
        synthetic(rng, truth, 0.0, 0.0, 0.5 * kDegree, "side" + std::to_string(k), true, 0.7));
  const auto result = workflows::estimate_campaign_totals(ms);
  const auto& report = result.configurations.front();
  REQUIRE(report.local_model);
  CHECK(has_term(report, "Cm", "delevator_other"));
  const auto& c = result.totals.configurations.front();
  std::size_t checked = 0;
  for (const auto& p : c.points) {
    if (p.alpha < c.alpha_min || p.alpha > c.alpha_max) continue;
    REQUIRE(p.elevator_sides);
    const double up = truth.at("Cmde", p.alpha, c.flap, c.thrust_coefficient);
    const auto& s = *p.elevator_sides;
    INFO("alpha " << p.alpha / kDegree << ": up " << s.cm_up.value << " +- " << s.cm_up.std_error
                  << ", down " << s.cm_down.value << " +- " << s.cm_down.std_error);
    CHECK(std::abs(s.cm_up.value - up) < 3.0 * s.cm_up.std_error);
    CHECK(std::abs(s.cm_down.value - 0.7 * up) < 3.0 * s.cm_down.std_error);
    // A 30 % difference is many sigma: the sides are told apart.
    CHECK(std::abs(s.cm_down.value - s.cm_up.value) > 10.0 * s.cm_down.std_error);
    ++checked;
  }
  CHECK(checked >= 3);
}

TEST_CASE("a local model with the elevator on one side of zero gives no slopes per side",
          "[campaign]") {
  // Elevator -9 deg +- 3 deg rms: a tenth of the samples on the trailing-edge-down side is
  // not there, so nothing is said per side (the builder keeps the tail's own shape).
  const Truth truth = linear_truth();
  std::mt19937 rng(13);
  std::vector<Maneuver> ms;
  for (int k = 0; k < 2; ++k)
    ms.push_back(synthetic(rng, truth, 0.0, 0.0, 0.5 * kDegree, "one" + std::to_string(k), true,
                           1.0, -9.0 * kDegree));
  const auto result = workflows::estimate_campaign_totals(ms);
  REQUIRE(result.configurations.front().local_model);
  CHECK_FALSE(has_term(result.configurations.front(), "Cm", "delevator_other"));
  for (const auto& p : result.totals.configurations.front().points)
    CHECK_FALSE(p.elevator_sides.has_value());
}

TEST_CASE("each axis's equations come from the maneuvers of that axis", "[campaign]") {
  // A longitudinal and a lateral maneuver in one configuration. The lateral one's CX CZ Cm
  // and the longitudinal one's CY Cl Cn are spoilt: with the axes given, neither reaches the
  // totals; without them both do.
  const Truth truth = linear_truth();
  std::mt19937 rng(13);
  const auto spoilt = [](const Maneuver& m, std::initializer_list<const char*> names) {
    std::vector<flight_data::Channel> channels = m.channels();
    for (auto& ch : channels)
      for (const char* n : names)
        if (ch.name == n)
          for (double& v : ch.si) v += 0.3;
    return Maneuver(m.metadata(), std::move(channels));
  };
  const std::vector<Maneuver> ms = {
      spoilt(synthetic(rng, truth, 0.0, 0.0, 0.5 * kDegree, "lon"), {"CY", "Cl", "Cn"}),
      spoilt(synthetic(rng, truth, 0.0, 0.0, 0.5 * kDegree, "lat"), {"CX", "CZ", "Cm"})};
  using workflows::ManeuverAxes;
  const auto split = workflows::estimate_campaign_totals(
      ms, {}, {ManeuverAxes::longitudinal, ManeuverAxes::lateral});
  const auto mixed = workflows::estimate_campaign_totals(ms);
  const auto at_zero = [](const workflows::CampaignEstimation& e) {
    return point_at(e.totals.configurations.front(), 0.0);
  };
  const auto s = at_zero(split), m = at_zero(mixed);
  const auto want = truth_totals(truth, 0.0, s.elevator, 0.0, 0.0);
  const double split_cz = s.cz.value - want.at("CZ");
  const double mixed_cz = m.cz.value - truth_totals(truth, 0.0, m.elevator, 0.0, 0.0).at("CZ");
  const double split_clp = s.lateral.cl_p.value - want.at("Clp");
  const double mixed_clp = m.lateral.cl_p.value - want.at("Clp");
  WARN("CZ error " << split_cz << " (sigma " << s.cz.std_error << ") split, " << mixed_cz
                   << " mixed; Clp error " << split_clp << " (sigma " << s.lateral.cl_p.std_error
                   << ") split, " << mixed_clp << " mixed");
  // Within the noise (4 sigma: two-sided p = 6e-5 for one draw), and the spoilt half of the
  // data (0.3 on CZ) is at least ten times that without the split.
  CHECK(std::abs(split_cz) < 4.0 * s.cz.std_error);
  CHECK(std::abs(split_clp) < 4.0 * s.lateral.cl_p.std_error);
  CHECK(std::abs(mixed_cz) > 10.0 * std::abs(split_cz));
  // A configuration without a lateral maneuver cannot estimate CY Cl Cn.
  CHECK_THROWS_AS(workflows::estimate_campaign_totals({ms[0]}, {}, {ManeuverAxes::longitudinal}),
                  InputError);
}
