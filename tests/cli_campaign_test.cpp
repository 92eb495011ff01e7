// The two-step flow `tailsim estimate FILE... --per-alpha-bin --totals-out t.csv` then
// `tailsim build` with a campaign naming t.csv, and the one-step campaign naming the maneuver
// files, on synthetic CSV maneuvers written here from a known truth (flap 0, CT 0, clean).
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "database_builder/estimated_totals_csv.h"
#include "tests/run_command.h"
#include "tests/temp_dir.h"

namespace fs = std::filesystem;
using tailsim::test::run_tailsim;
using tailsim::test::TempDir;

namespace {

constexpr double kDeg = M_PI / 180.0;

// Truth (per rad, α in rad): CZ at δe = 0, CZq, CZδe; Cm likewise; Cnβ. The other
// coefficients are noise about simple linear laws, enough for every equation to fit.
double cz0(double a) { return -0.37 - 5.2 * a + 2.0 * a * a; }
double cm0(double a) { return 0.02 - 0.6 * a + 1.0 * a * a; }
constexpr double kCZq = -20.0, kCZde = -0.6, kCmq = -34.0, kCmde = -1.74, kCnBeta = 0.07;

// One 20 s, 50 Hz maneuver about `alpha0_deg`: smooth random states and controls (three
// sines each), coefficients = truth + white noise. `ice` empty: no ice line.
std::string maneuver_csv(unsigned seed, double alpha0_deg, const std::string& ice) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> freq(0.1, 1.5), phase(0.0, 2.0 * M_PI);
  std::normal_distribution<double> white(0.0, 1.0);
  const auto signal = [&](double amp) {
    std::vector<double> f(3), p(3);
    for (int k = 0; k < 3; ++k) f[k] = freq(rng), p[k] = phase(rng);
    return [=](double t) {
      double x = 0.0;
      for (int k = 0; k < 3; ++k) x += amp * std::sin(2.0 * M_PI * f[k] * t + p[k]);
      return x * std::sqrt(2.0 / 3.0);
    };
  };
  const auto alpha = signal(0.9), beta = signal(4.0), phat = signal(0.02), qhat = signal(0.01),
             rhat = signal(0.01), elev = signal(3.0), ail = signal(5.0), rud = signal(5.0);
  std::ostringstream s;
  s.precision(10);
  s << "# aircraft: Test Otter\n# maneuver: synth" << seed << "\n# te_flap_deg: 0\n# CT_1: 0\n";
  if (!ice.empty()) s << "# ice: " << ice << "\n";
  s << "t_s,V_m/s,alpha_deg,beta_deg,p_rad/s,q_rad/s,r_rad/s,phi_deg,theta_deg,ax_g,ay_g,az_g,"
       "elevator_deg,aileron_deg,rudder_deg,phat_1,qhat_1,rhat_1,CX_1,CY_1,CZ_1,Cl_1,Cm_1,Cn_1\n";
  for (int i = 0; i < 1000; ++i) {
    const double t = 0.02 * i;
    const double a = (alpha0_deg + alpha(t)) * kDeg, b = beta(t) * kDeg,
                 de = (elev(t) - 2.0) * kDeg;
    const double da = ail(t) * kDeg, dr = rud(t) * kDeg;
    const double cx = -0.05 + 0.3 * a + 0.002 * white(rng);
    const double cz = cz0(a) + kCZq * qhat(t) + kCZde * de + 0.01 * white(rng);
    const double cm = cm0(a) + kCmq * qhat(t) + kCmde * de + 0.003 * white(rng);
    const double cy = -0.6 * b + 0.15 * dr + 0.002 * white(rng);
    const double cl = -0.1 * b - 0.5 * phat(t) - 0.16 * da + 5e-4 * white(rng);
    const double cn = kCnBeta * b - 0.2 * rhat(t) - 0.11 * dr + 5e-4 * white(rng);
    s << t << ",60," << a / kDeg << "," << b / kDeg << ",0,0,0,0,0,0,0,-1," << de / kDeg << ","
      << da / kDeg << "," << dr / kDeg << "," << phat(t) << "," << qhat(t) << "," << rhat(t) << ","
      << cx << "," << cy << "," << cz << "," << cl << "," << cm << "," << cn << "\n";
  }
  return s.str();
}

// Concatenation by append: GCC 12 -O3 gives a false -Wrestrict on "lit" + string (PR 105329).
template <class... Parts>
std::string cat(const Parts&... parts) {
  std::string s;
  (s.append(parts), ...);
  return s;
}

std::string quoted(const fs::path& p) { return std::string("'").append(p.string()).append("'"); }

// The shipped campaign with its inputs replaced by `inputs` (TOML lines).
std::string campaign_with(const std::string& inputs) {
  const std::string shipped =
      tailsim::test::slurp(fs::path(TAILSIM_SOURCE_DIR) / "data/campaigns/twin_otter.toml");
  const auto begin = shipped.find("[inputs]"), end = shipped.find("[tail]");
  REQUIRE(begin != std::string::npos);
  const std::string section =
      (fs::path(TAILSIM_SOURCE_DIR) / "data/windtunnel/osu_twin_otter_synthetic.csv").string();
  const std::string aircraft =
      (fs::path(TAILSIM_SOURCE_DIR) / "data/aircraft/dhc6_twin_otter.toml").string();
  std::string head = shipped.substr(0, begin);
  head.replace(head.find("\"../aircraft/dhc6_twin_otter.toml\""), 34, cat("\"", aircraft, "\""));
  return cat(head, "[inputs]\n", inputs, "section_data = \"", section, "\"\n\n",
             shipped.substr(end));
}

}  // namespace

TEST_CASE("estimate --per-alpha-bin --totals-out then build", "[cli][campaign]") {
  const TempDir dir;
  std::string files, toml_list;
  for (int k = 0; k < 8; ++k) {
    const auto f = dir.write(cat("m", std::to_string(k), ".csv"),
                             maneuver_csv(100 + k, -2.0 + 2.0 * k, "clean"));
    files.append(" ").append(quoted(f));
    toml_list.append(toml_list.empty() ? "" : ", ").append(cat("\"", f.string(), "\""));
  }
  const fs::path totals = dir.path() / "t.csv";

  const auto est = run_tailsim(
      cat("estimate", files, " --per-alpha-bin --totals-out ", quoted(totals), " --json"));
  REQUIRE(est.exit_code == 0);
  const auto j = nlohmann::json::parse(est.out);
  CHECK(j["method"] == "swr-per-alpha-bin");
  REQUIRE(j["configurations"].size() == 1);
  CHECK(j["configurations"][0]["maneuvers"].size() == 8);

  // The CSV against the truth: within 3 σ at every fitted breakpoint (σ the file's own).
  const auto t = tailsim::database_builder::read_estimated_totals_csv(totals);
  REQUIRE(t.configurations.size() == 1);
  const auto& c = t.configurations[0];
  int checked = 0;
  for (const auto& p : c.points) {
    if (p.alpha < c.alpha_min || p.alpha > c.alpha_max) continue;
    CHECK(std::abs(p.cz.value - (cz0(p.alpha) + kCZde * p.elevator)) < 3.0 * p.cz.std_error);
    CHECK(std::abs(p.cm.value - (cm0(p.alpha) + kCmde * p.elevator)) < 3.0 * p.cm.std_error);
    CHECK(std::abs(p.cm_q.value - kCmq) < 3.0 * p.cm_q.std_error);
    CHECK(std::abs(p.cz_elevator.value - kCZde) < 3.0 * p.cz_elevator.std_error);
    CHECK(std::abs(p.lateral.cn_beta.value - kCnBeta) < 3.0 * p.lateral.cn_beta.std_error);
    ++checked;
  }
  CHECK(checked >= 6);

  const auto campaign = dir.write("two_step.toml", campaign_with("totals = \"t.csv\"\n"));
  const auto built = run_tailsim(
      cat("build ", quoted(campaign), " --out ", quoted(dir.path() / "a.h5"), " --json"));
  REQUIRE(built.exit_code == 0);
  const auto b = nlohmann::json::parse(built.out);
  CHECK(b["inputs"].contains("input_totals_sha256"));
  CHECK(fs::exists(dir.path() / "a.h5"));

  // One step: the campaign names the maneuvers; the same totals, so the same tables.
  const auto direct =
      dir.write("one_step.toml", campaign_with(cat("maneuvers = [", toml_list, "]\n")));
  const auto built2 =
      run_tailsim(cat("build ", quoted(direct), " --out ", quoted(dir.path() / "b.h5"), " --json"));
  REQUIRE(built2.exit_code == 0);
  const auto b2 = nlohmann::json::parse(built2.out);
  CHECK(b2["inputs"].contains("input_maneuver_7_sha256"));
  CHECK(b2["configurations"] == b["configurations"]);
}

TEST_CASE("estimate --per-alpha-bin: usage and missing metadata", "[cli][campaign]") {
  const TempDir dir;
  const auto f = quoted(dir.write("noice.csv", maneuver_csv(7, 4.0, "")));
  // The per-bin model is fixed: --model and --method do not apply; --totals-out needs it.
  CHECK(run_tailsim(cat("estimate ", f, " --per-alpha-bin --model lat")).exit_code == 2);
  CHECK(run_tailsim(cat("estimate ", f, " --model lat --totals-out x.csv")).exit_code == 2);
  CHECK(run_tailsim(cat("estimate ", f)).exit_code == 2);
  const auto r = run_tailsim(
      cat("estimate ", f, " --per-alpha-bin --totals-out ", quoted(dir.path() / "x.csv")));
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("noice.csv") != std::string::npos);
  CHECK(r.err.find("ice") != std::string::npos);
  CHECK(r.err.find('\n') == r.err.size() - 1);
  CHECK_FALSE(fs::exists(dir.path() / "x.csv"));
}
