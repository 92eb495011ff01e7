// The tables' validity envelope (issue 21) through the command line: a build and a pipeline
// from a campaign without its flap-20 maneuvers record flaps 0..10 and no "estimated"
// breakpoint past them; the reference totals' candidate says "reference model"; publish,
// show, diff, the JSBSim export and tune keep or show it; sim, replay and pushover warn once
// per table when a run leaves it; a file written without envelopes still reads.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "core/aero_database.h"
#include "core/units.h"
#include "flight_data/read_maneuver.h"
#include "tests/candidate_database.h"
#include "tests/run_command.h"
#include "tests/temp_dir.h"
#include "workflows/tuning_parameters.h"

namespace fs = std::filesystem;
using nlohmann::json;
using tailsim::test::run_tailsim;
using tailsim::test::slurp;
using tailsim::test::TempDir;
using tailsim::units::kDegree;

namespace {

const fs::path kSource = TAILSIM_SOURCE_DIR;
const fs::path kData = kSource / "data";

std::string quoted(const fs::path& p) { return std::string("'").append(p.string()).append("'"); }

// The clean CT-0 estimation maneuvers of the shipped campaign at flaps 0 and 10: the flight
// test without flap 20 (nor the power settings, to keep the build small).
std::vector<fs::path> flap_0_10_maneuvers() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(kData / "campaign")) {
    const std::string name = e.path().filename().string();
    if ((name.starts_with("f00_ct000_clean_cmb") || name.starts_with("f10_ct000_clean_cmb")) &&
        name.ends_with(".csv"))
      files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The shipped build campaign with absolute paths; with `maneuvers` its totals are estimated
// from them instead of the reference totals.
fs::path build_campaign(const TempDir& dir, const std::vector<fs::path>& maneuvers) {
  std::string text = slurp(kData / "campaigns" / "twin_otter.toml");
  text = std::regex_replace(text, std::regex("section_data = \"\\.\\./"),
                            "section_data = \"" + kData.string() + "/");
  text = std::regex_replace(text, std::regex("aircraft = \"\\.\\./"),
                            "aircraft = \"" + kData.string() + "/");
  std::string list;
  for (const fs::path& m : maneuvers) list += (list.empty() ? "\"" : ", \"") + m.string() + "\"";
  text = std::regex_replace(
      text, std::regex("totals = \"reference_totals.csv\""),
      maneuvers.empty() ? "totals = \"" + (kData / "campaigns/reference_totals.csv").string() + "\""
                        : "maneuvers = [" + list + "]");
  return dir.write(maneuvers.empty() ? "reference.toml" : "no_flap_20.toml", text);
}

fs::path build(const TempDir& dir, const std::vector<fs::path>& maneuvers, const char* out) {
  const fs::path candidate = dir.path() / out;
  const auto r = run_tailsim("build " + quoted(build_campaign(dir, maneuvers)) + " --out " +
                             quoted(candidate));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  return candidate;
}

json show(const std::string& what, const std::string& extra = "") {
  const auto r = run_tailsim("db show " + what + " --json" + extra);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  return json::parse(r.out);
}

const json& table(const json& doc, const std::string& path) {
  for (const json& t : doc["tables"])
    if (t["path"] == path) return t;
  FAIL("no table " << path);
  return doc;
}

// The axis index of `name` in a table of db show.
std::size_t axis_of(const json& t, const char* name) {
  for (std::size_t i = 0; i < t["axes"].size(); ++i)
    if (t["axes"][i]["name"] == name) return i;
  FAIL("no axis " << name);
  return 0;
}

const json* covered(const json& envelope, const char* variable) {
  for (const json& c : envelope["covered"])
    if (c["variable"] == variable) return &c;
  return nullptr;
}

const tailsim::TableGrid& grid_of(const tailsim::AeroDatabase& db, const std::string& path) {
  for (const auto& [p, t] : tailsim::database_tables(db))
    if (p == path) return t->grid();
  FAIL("no table " << path);
  return db.wing_body().cx.grid();
}

// The warning lines of stderr.
std::vector<std::string> warnings(const std::string& err) {
  std::vector<std::string> lines;
  std::istringstream in(err);
  for (std::string line; std::getline(in, line);)
    if (line.starts_with("tailsim: warning: ")) lines.push_back(line);
  return lines;
}

// Every table path each warning line names (the words starting with '/').
std::vector<std::string> warned_tables(const std::vector<std::string>& lines) {
  std::vector<std::string> tables;
  for (const std::string& line : lines) {
    std::istringstream words(line);
    for (std::string w; words >> w;)
      if (w.starts_with("/")) tables.push_back(w.back() == ',' ? w.substr(0, w.size() - 1) : w);
  }
  return tables;
}

const char* kCase = R"(duration_s = 3.0
[trim]
kcas = KCAS
alt_ft = 7000.0
flap_deg = FLAP
ice = "clean"
weight_lb = 10000.0
gamma_deg = 0.0
[inputs]
elevator_deg = [[0.0, 0.0], [1.0, 0.0], [1.5, -1.0], [2.0, 1.0], [2.5, 0.0]]
)";

fs::path sim_case(const TempDir& dir, const char* name, const char* flap, const char* kcas) {
  std::string text = kCase;
  text.replace(text.find("FLAP"), 4, flap);
  text.replace(text.find("KCAS"), 4, kcas);
  return dir.write(name, text);
}

}  // namespace

TEST_CASE("a build without flap-20 maneuvers records flaps 0..10 and estimates nothing past them",
          "[envelope]") {
  const TempDir dir;
  const std::vector<fs::path> files = flap_0_10_maneuvers();
  REQUIRE(files.size() == 10);
  const fs::path c = build(dir, files, "no_flap_20.h5");
  const json doc = show(quoted(c));
  REQUIRE(doc["envelope"]["recorded"] == true);
  const tailsim::AeroDatabase database = tailsim::read_aero_database(c);

  // The airspeeds flown, read from the files themselves.
  double v_min = std::numeric_limits<double>::infinity(), v_max = -v_min;
  for (const fs::path& f : files)
    for (const auto& m : tailsim::flight_data::read_maneuvers(f))
      for (const double v : m.values("V")) {
        v_min = std::min(v_min, v);
        v_max = std::max(v_max, v);
      }

  std::size_t with_flap = 0;
  for (const json& t : doc["tables"]) {
    const std::string path = t["path"];
    INFO(path);
    const json& e = t["envelope"];
    REQUIRE(e["recorded"] == true);
    if (path.starts_with("/tail/")) {
      CHECK(e["source"].get<std::string>().starts_with("wind-tunnel section data"));
      continue;
    }
    CHECK(e["source"].get<std::string>().find("10 maneuvers") != std::string::npos);
    const std::size_t f = axis_of(t, "flap");
    ++with_flap;
    const json* flap = covered(e, "flap");
    REQUIRE(flap != nullptr);
    CHECK((*flap)["min"].get<double>() == 0.0);
    CHECK((*flap)["max"].get<double>() == Approx(10.0 * kDegree).epsilon(1e-12));
    // The database's flaps are the build campaign's 0..40 deg: 0 and 10 flown, 20..40 not.
    const json& status = e["axes"][f]["status"];
    REQUIRE(status.size() == 5);
    const bool iced_eta = path == "/eta_t/eta_t_iced";
    for (std::size_t k = 0; k < 5; ++k) {
      INFO(k);
      const std::string s = status[k];
      if (k < 2 && !iced_eta)
        CHECK(s == "estimated");
      else
        CHECK(s.starts_with("extrapolated: "));
    }
    // The publisher's valid flap range is the flown one.
    CHECK(t["axes"][f]["valid_range"][1].get<double>() == Approx(10.0 * kDegree).epsilon(1e-12));
    if (path.starts_with("/wing_body/") || path.starts_with("/lateral/")) {
      const json* v = covered(e, "airspeed");
      REQUIRE(v != nullptr);
      CHECK((*v)["min"].get<double>() == v_min);
      CHECK((*v)["max"].get<double>() == v_max);
    }
    if (path.starts_with("/lateral/")) CHECK(covered(e, "beta") != nullptr);
    // Along alpha: estimated exactly at the breakpoints inside the covered range.
    if (path != "/eta_t/eta_t_clean" && !iced_eta) {
      const std::size_t a = axis_of(t, "alpha");
      const json* alpha = covered(e, "alpha");
      REQUIRE(alpha != nullptr);
      const double lo = (*alpha)["min"], hi = (*alpha)["max"];
      const json& s = e["axes"][a]["status"];
      const std::vector<double>& b = grid_of(database, path).axis(a).breakpoints;
      REQUIRE(s.size() == b.size());
      std::size_t inside = 0;
      for (std::size_t k = 0; k < b.size(); ++k) {
        INFO(b[k]);
        const bool in = b[k] >= lo && b[k] <= hi;
        inside += in;
        CHECK((s[k] == "estimated") == in);
      }
      CHECK(inside >= 2);
      CHECK(b.size() > inside);  // extended past the flight test
    }
  }
  CHECK(with_flap == 25);  // 6 wing-body, 2 eta_t, 2 downwash, 15 lateral

  SECTION("publishing keeps the envelope, the valid ranges now the builder's") {
    const fs::path registry = dir.path() / "tables";
    const auto p = run_tailsim("db publish --unaccepted " + quoted(c) +
                               " --version 1.0.0 --registry " + quoted(registry));
    INFO(p.err);
    REQUIRE(p.exit_code == 0);
    const json v = show("1.0.0", " --registry " + quoted(registry));
    CHECK(v["envelope"] == doc["envelope"]);
    const auto text = run_tailsim("db show 1.0.0 --registry " + quoted(registry));
    CHECK(text.out.find("flap [deg]: 0..10 estimated; 20..40 extrapolated: highest_tested_flap") !=
          std::string::npos);
  }

  SECTION("a flap-20 maneuver replayed with it warns once per table, naming flap 20") {
    const auto r =
        run_tailsim("replay --db " + quoted(c) + " " +
                    quoted(kData / "campaign" / "f20_ct000_clean_lon_e211_78kt.csv") + " --json");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK_NOTHROW(json::parse(r.out));  // warnings on stderr only
    const auto lines = warnings(r.err);
    REQUIRE_FALSE(lines.empty());
    const auto tables = warned_tables(lines);
    for (const std::string& t : tables) CHECK(std::count(tables.begin(), tables.end(), t) == 1);
    CHECK(std::find(tables.begin(), tables.end(), "/wing_body/CX_wb") != tables.end());
    CHECK(r.err.find("queried at flap = 20 deg, outside its estimated envelope 0..10 deg "
                     "(extrapolated: highest_tested_flap)") != std::string::npos);
  }
}

TEST_CASE("a pipeline on a campaign without its flap-20 maneuvers records flaps 0..10",
          "[envelope][pipeline]") {
  // The defect of issue 21: such a run published flap valid 0..40 deg on every table.
  const TempDir dir;
  std::string text = slurp(kData / "campaign" / "campaign.toml");
  const std::string base = (kData / "campaign").string() + "/";
  text = std::regex_replace(text, std::regex("(build|nasa_folder) = \""), "$1 = \"" + base);
  text = std::regex_replace(text, std::regex("\nfile = \"(?!totter|oe_)"), "\nfile = \"" + base);
  // Drop every [[maneuver]] at flap 20.
  std::string kept;
  std::size_t removed = 0;
  for (std::size_t at = 0; at < text.size();) {
    std::size_t next = text.find("\n[[maneuver]]", at + 1);
    if (next == std::string::npos) next = text.size();
    const std::string block = text.substr(at, next - at);
    if (block.find("[[maneuver]]") != std::string::npos &&
        block.find("\nflap_deg = 20") != std::string::npos)
      ++removed;
    else
      kept += block;
    at = next;
  }
  REQUIRE(removed == 22);
  const fs::path campaign = dir.write("campaign.toml", kept);
  const auto r =
      run_tailsim("pipeline " + quoted(campaign) + " --out " + quoted(dir.path() / "out") +
                  " --registry " + quoted(dir.path() / "tables") + " --json");
  INFO(r.err);
  REQUIRE((r.exit_code == 0 || r.exit_code == 1));  // acceptance is not what is tested here
  const json doc = show(quoted(dir.path() / "out" / "candidate.h5"));
  for (const char* path : {"/wing_body/CX_wb", "/wing_body/Cm_wb", "/lateral/Cn_beta",
                           "/downwash/epsilon", "/eta_t/eta_t_clean"}) {
    INFO(path);
    const json& t = table(doc, path);
    const json* flap = covered(t["envelope"], "flap");
    REQUIRE(flap != nullptr);
    CHECK((*flap)["max"].get<double>() == Approx(10.0 * kDegree).epsilon(1e-12));
    const json& status = t["envelope"]["axes"][axis_of(t, "flap")]["status"];
    CHECK(status[1] == "estimated");                          // 10 deg
    CHECK(status[2] == "extrapolated: highest_tested_flap");  // 20 deg
    CHECK(t["axes"][axis_of(t, "flap")]["valid_range"][1].get<double>() ==
          Approx(10.0 * kDegree).epsilon(1e-12));
  }
}

TEST_CASE("the reference totals' candidate says reference model and estimates nothing",
          "[envelope]") {
  const TempDir dir;
  const fs::path c = build(dir, {}, "reference.h5");
  const json doc = show(quoted(c));
  for (const json& t : doc["tables"]) {
    const std::string path = t["path"];
    INFO(path);
    const json& e = t["envelope"];
    REQUIRE(e["recorded"] == true);
    if (path.starts_with("/tail/")) continue;  // from the section data, not the totals
    CHECK(e["source"].get<std::string>().find("reference model: ") != std::string::npos);
    for (const json& axis : e["axes"])
      for (const json& s : axis["status"]) CHECK(s != "estimated");
    // The reference totals are given at flaps 0 and 10, alpha -2..12 deg.
    CHECK((*covered(e, "flap"))["max"].get<double>() == Approx(10.0 * kDegree).epsilon(1e-12));
    if (const json* a = covered(e, "alpha")) {
      CHECK((*a)["min"].get<double>() == Approx(-2.0 * kDegree).epsilon(1e-12));
      CHECK((*a)["max"].get<double>() == Approx(12.0 * kDegree).epsilon(1e-12));
    }
  }

  SECTION("sim inside the envelope says nothing; at flap 30 one warning per table") {
    const auto inside = run_tailsim("sim --db " + quoted(c) + " --case " +
                                    quoted(sim_case(dir, "in.toml", "0.0", "120.0")));
    INFO(inside.err);
    REQUIRE(inside.exit_code == 0);
    CHECK(warnings(inside.err).empty());

    const auto r = run_tailsim("sim --db " + quoted(c) + " --case " +
                               quoted(sim_case(dir, "f30.toml", "30.0", "90.0")) + " --json");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK_NOTHROW(json::parse(r.out));
    const auto lines = warnings(r.err);
    const auto tables = warned_tables(lines);
    for (const std::string& t : tables) CHECK(std::count(tables.begin(), tables.end(), t) == 1);
    bool eta = false;
    for (const std::string& line : lines)
      if (line.find("/eta_t/eta_t_clean") != std::string::npos) {
        eta = true;
        CHECK(line.find("queried at flap = 30 deg, outside its estimated envelope 0..10 deg "
                        "(extrapolated: highest_tested_flap)") != std::string::npos);
      }
    CHECK(eta);
    // The iced tail was not flown: its tables are not warned about.
    CHECK(std::none_of(tables.begin(), tables.end(),
                       [](const std::string& t) { return t.starts_with("/tail/iced/"); }));
  }

  SECTION("pushover at flap 30 warns, its JSON intact") {
    const auto r =
        run_tailsim("pushover --db " + quoted(c) + " --flap-deg 30 --kcas 90 --ice clean --json");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK_NOTHROW(json::parse(r.out));
    CHECK(r.err.find("queried at flap = 30 deg") != std::string::npos);
  }

  SECTION("diff says where envelopes differ; the JSBSim export carries them") {
    const fs::path estimated = build(dir, flap_0_10_maneuvers(), "estimated.h5");
    const auto same = run_tailsim("db diff " + quoted(c) + " " + quoted(c));
    CHECK(same.out.find("envelope differs") == std::string::npos);
    const auto d = run_tailsim("db diff " + quoted(c) + " " + quoted(estimated));
    INFO(d.err);
    REQUIRE(d.exit_code == 0);
    CHECK(std::regex_search(d.out, std::regex("/wing_body/CX_wb +envelope differs: source, "
                                              "covered alpha")));
    const json dj =
        json::parse(run_tailsim("db diff " + quoted(c) + " " + quoted(estimated) + " --json").out);
    for (const json& t : dj["tables"])
      if (t["path"] == "/wing_body/CX_wb")
        CHECK(t["envelope_difference"].get<std::string>().starts_with("source"));

    const fs::path xml = dir.path() / "a.xml";
    REQUIRE(run_tailsim("db export --jsbsim " + quoted(c) + " --out " + quoted(xml)).exit_code ==
            0);
    const std::string x = slurp(xml);
    CHECK(x.find("<!-- envelope of /wing_body/CX_wb: reference model: ") != std::string::npos);
    CHECK(x.find("flap: 0..10 deg reference, 20..40 deg extrapolated: highest_tested_flap") !=
          std::string::npos);
  }

  SECTION("tuning keeps the envelope") {
    const tailsim::AeroDatabase db = tailsim::read_aero_database(c);
    const auto params =
        tailsim::workflows::parse_tuning_parameters(db, "Cmq_wb", tailsim::IceState::clean);
    const tailsim::AeroDatabase tuned =
        tailsim::workflows::tuned_database(db, params, {1.1}, tailsim::IceState::clean);
    CHECK(tuned.envelope() == db.envelope());
    CHECK(tuned.wing_body().cm_q.values() != db.wing_body().cm_q.values());
  }
}

TEST_CASE("a file written without envelopes reads, shows 'not recorded' and warns of nothing",
          "[envelope]") {
  const TempDir dir;
  const fs::path old = tailsim::test::write_candidate(dir.path() / "old.h5");
  const json doc = show(quoted(old));
  CHECK(doc["envelope"]["recorded"] == false);
  for (const json& t : doc["tables"]) CHECK(t["envelope"]["recorded"] == false);
  const auto text = run_tailsim("db show " + quoted(old));
  CHECK(text.out.find("envelope: not recorded") != std::string::npos);
  const auto r = run_tailsim("sim --db " + quoted(old) + " --case " +
                             quoted(sim_case(dir, "c.toml", "0.0", "100.0")));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(warnings(r.err).empty());
}
