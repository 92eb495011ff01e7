// `tailsim sim` and `tailsim replay` on a database file written from the linear UIUC Twin
// Otter (simulator/linear_database.h): case files in TOML and JSON (strict keys), the CSV
// columns of cli-contract.md, the HDF5 output replayed through `tailsim replay` (a run
// replayed with its own surfaces must match itself), and bad usage.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "core/aero_database.h"
#include "core/atomic_file.h"
#include "core/units.h"
#include "simulator/linear_database.h"
#include "synthetic/reference_twin_otter.h"
#include "tests/run_command.h"
#include "tests/temp_dir.h"
#include "workflows/maneuver_replay.h"

namespace fs = std::filesystem;
using tailsim::test::run_tailsim;
using tailsim::test::TempDir;

namespace {

std::string quoted(const fs::path& p) { return std::string("'").append(p.string()).append("'"); }

struct Fixture {
  TempDir dir;
  fs::path db = dir.path() / "linear.h5";
  Fixture() {
    tailsim::write_aero_database(
        db, tailsim::simulator::make_linear_database(tailsim::simulator::uiuc_twin_otter_linear()),
        tailsim::Publish::replace);
  }
  std::string args(const std::string& case_name, const std::string& text) const {
    return std::string("sim --db ")
        .append(quoted(db))
        .append(" --case ")
        .append(quoted(dir.write(case_name, text)));
  }
};

const char* kDoubletToml = R"(# elevator doublet from a level trim
duration_s = 6.0
[trim]
kcas = 100.0
alt_ft = 7000.0
flap_deg = 0.0
ice = "clean"
weight_lb = 10000.0
gamma_deg = 0.0
[inputs]
elevator_deg = [[0.0, 0.0], [1.0, 0.0], [1.5, -2.0], [2.0, 2.0], [2.5, 0.0]]
aileron_deg = [[0.0, 0.0], [3.0, 0.0], [3.5, 1.0], [4.0, 0.0]]
)";

const char* kDoubletJson = R"({"duration_s": 6.0,
 "trim": {"kcas": 100.0, "alt_ft": 7000.0, "flap_deg": 0.0, "ice": "clean",
          "weight_lb": 10000.0, "gamma_deg": 0.0},
 "inputs": {"elevator_deg": [[0.0, 0.0], [1.0, 0.0], [1.5, -2.0], [2.0, 2.0], [2.5, 0.0]],
            "aileron_deg": [[0.0, 0.0], [3.0, 0.0], [3.5, 1.0], [4.0, 0.0]]}})";

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
  return cells;
}

}  // namespace

TEST_CASE("tailsim sim writes the contract's CSV columns", "[cli][sim]") {
  const Fixture f;
  const fs::path out = f.dir.path() / "run.csv";
  const auto r =
      run_tailsim(f.args("doublet.toml", kDoubletToml) + " --out " + quoted(out) + " --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["converged"] == true);
  CHECK(j["samples"] == 301);  // 6 s at 50 Hz
  CHECK(std::abs(j["trim"]["max_residual"].get<double>()) < 1e-10);

  std::ifstream csv(out);
  std::string header, first;
  std::vector<std::string> lines;
  std::getline(csv, header);
  while (header.rfind("#", 0) == 0) std::getline(csv, header);
  for (std::string l; std::getline(csv, l);) lines.push_back(l);
  REQUIRE(lines.size() == 301);
  const std::vector<std::string> cols = split(header);
  const auto index = [&](const std::string& name) {
    const auto it = std::find(cols.begin(), cols.end(), name);
    return it == cols.end() ? -1 : static_cast<int>(it - cols.begin());
  };
  for (const char* c : {"t_s", "V_ft/s", "alpha_deg", "beta_deg", "p_deg/s", "q_deg/s", "r_deg/s",
                        "phi_deg", "theta_deg", "psi_deg", "nz_g", "elevator_deg", "alpha_tail_deg",
                        "hinge_moment_ftlbf", "stick_force_lbf", "alt_ft"}) {
    INFO(c);
    CHECK(index(c) >= 0);
  }
  const std::vector<std::string> row0 = split(lines.front()), last = split(lines.back());
  // The trim point as the first row: alpha and elevator of the JSON's trim, 1 g, 7,000 ft,
  // and the calibrated airspeed the case asked for. The case's 100 KCAS became a TAS
  // through core/airspeed.h; the CSV's V_cas comes back through the simulator's own
  // formula (simulation.h), so this closes the loop between two implementations (1e-6 kt).
  CHECK(std::stod(row0[index("alpha_deg")]) ==
        Approx(j["trim"]["alpha_deg"].get<double>()).epsilon(1e-8));
  CHECK(std::stod(row0[index("elevator_deg")]) ==
        Approx(j["trim"]["elevator_deg"].get<double>()).epsilon(1e-8));
  CHECK(std::stod(row0[index("V_cas_kt")]) == Approx(100.0).epsilon(1e-8));
  CHECK(std::stod(row0[index("alt_ft")]) == Approx(7000.0).epsilon(1e-10));
  CHECK(std::stod(row0[index("nz_g")]) ==
        Approx(std::cos(std::stod(row0[index("alpha_deg")]) * M_PI / 180)).epsilon(1e-6));
  CHECK(std::stod(last[index("t_s")]) == Approx(6.0));
  // The doublet at 1.5 s: the elevator history of the case on top of the trim (row 75).
  const std::vector<std::string> row75 = split(lines[75]);
  CHECK(std::stod(row75[index("elevator_deg")]) ==
        Approx(j["trim"]["elevator_deg"].get<double>() - 2.0).epsilon(1e-8));

  // The same case in JSON gives the same file, byte for byte.
  const fs::path out2 = f.dir.path() / "run2.csv";
  const auto r2 = run_tailsim(f.args("doublet.json", kDoubletJson) + " --out " + quoted(out2));
  INFO(r2.err);
  REQUIRE(r2.exit_code == 0);
  CHECK(tailsim::test::slurp(out) == tailsim::test::slurp(out2));
}

TEST_CASE("tailsim sim runs the stick-force and load-factor inputs", "[cli][sim]") {
  const Fixture f;
  const std::string trim = "duration_s = 4.0\n[trim]\nktas = 110.0\nalt_ft = 5000.0\n";
  const auto pull = run_tailsim(
      f.args("pull.toml",
             trim + "[inputs]\nstick_force_lbf = [[0.0, 0.0], [0.5, 0.0], [0.6, 10.0]]\n") +
      " --json");
  INFO(pull.err);
  REQUIRE(pull.exit_code == 0);
  const auto jp = nlohmann::json::parse(pull.out);
  CHECK(jp["time_step_s"] == 0.005);
  CHECK(jp["max_nz"].get<double>() > 1.05);  // a 10-lbf pull raises nz
  const auto nz = run_tailsim(
      f.args("nz.toml", trim + "[inputs]\nload_factor = [[0.0, 1.0], [0.5, 1.0], [0.6, 1.2]]\n") +
      " --json");
  INFO(nz.err);
  REQUIRE(nz.exit_code == 0);
  const auto jn = nlohmann::json::parse(nz.out);
  CHECK(jn["max_nz"].get<double>() > 1.1);
  CHECK(jn["max_nz"].get<double>() < 1.5);
}

TEST_CASE("tailsim sim --json reports the step it took", "[cli][sim]") {
  // A prescribed elevator steps at most 0.02 s: at 50 Hz output that is the step, at
  // 200 Hz every output interval is one step of 0.005 s.
  const Fixture f;
  for (const auto& [rate, step, steps] : {std::tuple{50.0, 0.02, 300}, {200.0, 0.005, 1200}}) {
    INFO(rate << " Hz");
    const auto r = run_tailsim(
        f.args("rate.toml", "output_rate_hz = " + std::to_string(rate) + "\n" + kDoubletToml) +
        " --json");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["time_step_s"].get<double>() == Approx(step).epsilon(1e-12));
    CHECK(j["steps"] == steps);  // 6 s in steps of that length
  }
}

TEST_CASE("tailsim sim parses case files strictly", "[cli][sim]") {
  const Fixture f;
  const auto unknown =
      run_tailsim(f.args("bad.toml", std::string(kDoubletToml) + "extra_key = 1\n"));
  CHECK(unknown.exit_code == 1);
  CHECK(unknown.err.find("extra_key") != std::string::npos);
  CHECK(unknown.err.find("bad.toml") != std::string::npos);
  const auto nested = run_tailsim(f.args(
      "bad2.json", R"({"duration_s": 1, "trim": {"kcas": 100, "alt_ft": 7000, "mach": 0.2}})"));
  CHECK(nested.exit_code == 1);
  CHECK(nested.err.find("mach") != std::string::npos);
  CHECK(nested.err.find("bad2.json") != std::string::npos);
  const auto two =
      run_tailsim(f.args("two.toml",
                         "duration_s = 1.0\n[trim]\nkcas = 100.0\nalt_ft = 7000.0\n[inputs]\n"
                         "elevator_deg = [[0.0, 1.0]]\nload_factor = [[0.0, 1.0]]\n"));
  CHECK(two.exit_code == 1);
  const auto speeds = run_tailsim(f.args(
      "speeds.toml", "duration_s = 1.0\n[trim]\nkcas = 100.0\nktas = 110.0\nalt_ft = 7000.0\n"));
  CHECK(speeds.exit_code == 1);
  const auto order =
      run_tailsim(f.args("order.toml",
                         "duration_s = 1.0\n[trim]\nkcas = 100.0\nalt_ft = 7000.0\n[inputs]\n"
                         "aileron_deg = [[1.0, 0.0], [0.5, 1.0]]\n"));
  CHECK(order.exit_code == 1);
  CHECK(order.err.find("aileron_deg") != std::string::npos);
  const auto usage = run_tailsim(std::string("sim --db ").append(quoted(f.db)));
  CHECK(usage.exit_code == 2);
  const auto ext = run_tailsim(f.args("ok.toml", kDoubletToml) + " --out run.txt");
  CHECK(ext.exit_code == 2);
}

TEST_CASE("tailsim sim refuses numbers outside their allowed ranges, naming file and key",
          "[cli][sim]") {
  const Fixture f;
  const auto run = [&](const std::string& from, const std::string& to) {
    std::string text = kDoubletToml;
    REQUIRE(text.find(from) != std::string::npos);
    text.replace(text.find(from), from.size(), to);
    const auto r = run_tailsim(f.args("hostile.toml", text));
    INFO(r.err);
    CHECK(r.exit_code == 1);
    CHECK(r.err.find("hostile.toml:") != std::string::npos);
    return r.err;
  };
  // Once gigabytes, then a bare std::bad_alloc naming nothing.
  CHECK(run("duration_s = 6.0", "duration_s = 1e9")
            .find("channel 'duration_s': duration_s = 1e+09 is outside the allowed range "
                  "0.01..3600 s") != std::string::npos);
  CHECK(run("duration_s = 6.0", "duration_s = 3600.0\noutput_rate_hz = 1000.0")
            .find("more than the 360001 allowed") != std::string::npos);
  // Once an error without file or key.
  CHECK(run("kcas = 100.0", "kcas = 1e9").find("channel 'kcas'") != std::string::npos);
  // Once run.
  CHECK(run("[1.5, -2.0]", "[1.5, -1e9]").find("allowed range -60..60 deg") != std::string::npos);
  CHECK(run("alt_ft = 7000.0", "alt_ft = nan").find("channel 'alt_ft'") != std::string::npos);
  CHECK(run("weight_lb = 10000.0", "weight_lb = inf").find("channel 'weight_lb'") !=
        std::string::npos);
}

TEST_CASE("tailsim replay of a simulated run matches it", "[cli][replay]") {
  const Fixture f;
  const fs::path run = f.dir.path() / "doublet.h5";
  const auto s = run_tailsim(f.args("doublet.toml", kDoubletToml) + " --out " + quoted(run));
  INFO(s.err);
  REQUIRE(s.exit_code == 0);
  const auto r = run_tailsim(std::string("replay --db ")
                                 .append(quoted(f.db))
                                 .append(" ")
                                 .append(quoted(run))
                                 .append(" --json"));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["maneuvers"].size() == 1);
  const auto& m = j["maneuvers"][0];
  CHECK(m["path"] == run.string());
  for (const char* c : {"V", "alpha", "beta", "p", "q", "r", "phi", "theta", "az"}) {
    INFO(c);
    REQUIRE(m["channels"].contains(c));
    // The replay drives the model with the run's own 50-Hz surfaces (whose breakpoints lie
    // on samples) from its first sample: the same run up to the HDF5 round trip (exact)
    // and rounding. Bar 1e-8 on U.
    CHECK(m["channels"][c]["theil_u"].get<double>() < 1e-8);
    CHECK(m["channels"][c].contains("rms"));
  }
  CHECK(m["channels"]["alpha"]["corr"].get<double>() == Approx(1.0).epsilon(1e-9));
  // --trim-start: the trim at the first sample's V, altitude and gamma is the case's own
  // trim (to its 1e-10 residual), so the run is the same again.
  const auto t = run_tailsim(std::string("replay --trim-start --db ")
                                 .append(quoted(f.db))
                                 .append(" ")
                                 .append(quoted(run))
                                 .append(" --json"));
  INFO(t.err);
  REQUIRE(t.exit_code == 0);
  CHECK(nlohmann::json::parse(t.out)["maneuvers"][0]["channels"]["q"]["theil_u"].get<double>() <
        1e-6);
  // --start-window: the run is in trim until its doublet at 1 s on the very model it is
  // replayed with, so the window is 1 s, its trim biases vanish (to the record's rounding)
  // and the replay is the run again.
  const auto w = run_tailsim(std::string("replay --start-window 1.0 --db ")
                                 .append(quoted(f.db))
                                 .append(" ")
                                 .append(quoted(run))
                                 .append(" --json"));
  INFO(w.err);
  REQUIRE(w.exit_code == 0);
  const auto wm = nlohmann::json::parse(w.out)["maneuvers"][0];
  REQUIRE(wm.contains("start_window"));
  CHECK(wm["start_window"]["duration_s"].get<double>() == Approx(1.0).margin(0.021));
  for (const auto& [name, b] : wm["start_window"]["bias"].items()) {
    INFO(name);
    CHECK(std::abs(b.get<double>()) < 1e-9);
  }
  CHECK(wm["channels"]["q"]["theil_u"].get<double>() < 1e-6);
  CHECK(run_tailsim(std::string("replay --start-window 1.0 --trim-start --db ")
                        .append(quoted(f.db))
                        .append(" ")
                        .append(quoted(run)))
            .exit_code == 2);
  const auto missing = run_tailsim(std::string("replay --db ")
                                       .append(quoted(f.db))
                                       .append(" ")
                                       .append(quoted(f.dir.path() / "none.csv")));
  CHECK(missing.exit_code == 1);
}

TEST_CASE("replay records take CT from thrust and qbar", "[cli][replay]") {
  // CT = (thrust + thrust2) / (qbar S), S the database's: 1500 N at 2000 Pa, 2000 N at 1000 Pa.
  using tailsim::flight_data::Channel;
  const auto si = [](const char* u) { return tailsim::units::parse(u); };
  tailsim::flight_data::Metadata md;
  md.source_file = "synthetic";
  md.maneuver_id = "ct";
  const std::vector<Channel> ch{{"t", si("s"), {0.0, 0.02, 0.04}},
                                {"V", si("m/s"), {50.0, 50.0, 50.0}},
                                {"alpha", si("rad"), {0.05, 0.05, 0.05}},
                                {"theta", si("rad"), {0.05, 0.05, 0.05}},
                                {"alt", si("m"), {1000.0, 1000.0, 1000.0}},
                                {"elevator", si("rad"), {0.0, 0.0, 0.0}},
                                {"thrust", si("N"), {1000.0, 1000.0, 2000.0}},
                                {"thrust2", si("N"), {500.0, 500.0, 0.0}},
                                {"qbar", si("Pa"), {2000.0, 2000.0, 1000.0}}};
  const tailsim::flight_data::Maneuver m(md, ch);
  const tailsim::AeroDatabase db = tailsim::synthetic::reference_twin_otter();
  const double s = db.wing().area;
  const tailsim::workflows::ManeuverReplay r = tailsim::workflows::replay_record(m, db);
  REQUIRE(r.record.thrust_coefficient.size() == 3);
  CHECK(r.record.thrust_coefficient[0] == Approx(1500.0 / (2000.0 * s)).epsilon(1e-15));
  CHECK(r.record.thrust_coefficient[2] == Approx(2000.0 / (1000.0 * s)).epsilon(1e-15));
  // Initial state from V and alpha (beta absent: 0): u = V cos alpha, w = V sin alpha.
  CHECK(r.record.initial[0] == Approx(50.0 * std::cos(0.05)).epsilon(1e-15));
  CHECK(r.record.initial[2] == Approx(50.0 * std::sin(0.05)).epsilon(1e-15));
  CHECK(r.record.aileron == std::vector<double>(3, 0.0));
}
