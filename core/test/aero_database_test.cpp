#include "core/aero_database.h"
#include "tests/temp_dir.h"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "core/hdf5_file.h"
#include "core/input_error.h"

namespace fs = std::filesystem;
using namespace tailsim;
using Catch::Matchers::Contains;

namespace {

using tailsim::test::TempDir;

Axis axis(const char* name, const char* unit, std::vector<double> b) {
  return Axis{name, unit, std::move(b), OutOfRange::clamp};
}
Axis alpha() { return axis("alpha", "rad", {-0.2, 0.0, 0.1, 0.35}); }
Axis flap() { return axis("flap", "rad", {0.0, 0.1745}); }
Axis thrust() { return axis("thrust_coefficient", "1", {0.0, 0.07, 0.14}); }

// Values that are not round in binary (sin of the index), so a lossy round trip shows.
GriddedTable table(const char* name, const char* unit, std::vector<Axis> axes, double seed) {
  std::size_t n = 1;
  for (const Axis& a : axes) n *= a.breakpoints.size();
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = std::sin(seed + 0.37 * static_cast<double>(i));
  return GriddedTable(name, unit, "test table", std::move(axes), std::move(v));
}

TailTables tail_tables(const char* ice, double seed) {
  const auto t = [&](const char* name, double s) {
    return table(
        name, "1",
        {axis("alpha_tail", "rad", {-0.3, 0.0, 0.2}), axis("elevator", "rad", {-0.46, 0.0, 0.25})},
        seed + s);
  };
  return TailTables{t("CL_t", 1), t("CD_t", 2), t("Cm_t", 3), t("Ch_t", 4),
                    table(ice, "1", {flap(), thrust()}, seed + 5)};
}

struct Parts {
  DatabaseIdentity id{"test", "a database for the tests", DatabaseKind::reference,
                      "made up; line 1\nline 2"};
  WingGeometry wing{39.02, 19.81, 1.98, std::nullopt};
  TailGeometry tail{9.10, 6.30, 1.45, 6.21, -0.0175, 2.73, 0.435, 7.71};
  WingBodyTables wb{table("CX_wb", "1", {alpha(), flap(), thrust()}, 10),
                    table("CZ_wb", "1", {alpha(), flap(), thrust()}, 11),
                    table("Cm_wb", "1", {alpha(), flap(), thrust()}, 12),
                    table("CZq_wb", "1/rad", {alpha(), flap()}, 13),
                    table("Cmq_wb", "1/rad", {alpha(), flap()}, 14),
                    table("Cm0_trim_bias", "1", {alpha(), flap(), thrust()}, 15)};
  TailTables clean = tail_tables("eta_t_clean", 20);
  TailTables iced = tail_tables("eta_t_iced", 30);
  DownwashTables dw{
      table("epsilon", "rad", {alpha(), flap(), thrust(), axis("airspeed", "m/s", {40, 70})}, 40),
      table("depsilon_dalpha", "1", {alpha(), flap(), thrust(), axis("airspeed", "m/s", {50})},
            41)};
  LateralTables lat = [] {
    const auto t = [](const char* name, double s) {
      return table(name, "1/rad", {alpha(), flap()}, s);
    };
    return LateralTables{t("CY_beta", 50), t("CY_p", 51),    t("CY_r", 52),    t("CY_da", 53),
                         t("CY_dr", 54),   t("Cl_beta", 55), t("Cl_p", 56),    t("Cl_r", 57),
                         t("Cl_da", 58),   t("Cl_dr", 59),   t("Cn_beta", 60), t("Cn_p", 61),
                         t("Cn_r", 62),    t("Cn_da", 63),   t("Cn_dr", 64)};
  }();

  std::optional<AircraftMassProperties> mass;

  AeroDatabase make() const {
    return AeroDatabase(id, wing, tail, wb, clean, iced, dw, lat, {}, mass);
  }
};

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

void require_same(const GriddedTable& a, const GriddedTable& b) {
  INFO(a.name());
  REQUIRE(a.name() == b.name());
  REQUIRE(a.unit() == b.unit());
  REQUIRE(a.description() == b.description());
  REQUIRE(same_bits(a.values(), b.values()));
  REQUIRE(a.grid().rank() == b.grid().rank());
  for (std::size_t i = 0; i < a.grid().rank(); ++i) {
    REQUIRE(a.grid().axis(i).name == b.grid().axis(i).name);
    REQUIRE(a.grid().axis(i).unit == b.grid().axis(i).unit);
    REQUIRE(a.grid().axis(i).out_of_range == b.grid().axis(i).out_of_range);
    REQUIRE(same_bits(a.grid().axis(i).breakpoints, b.grid().axis(i).breakpoints));
  }
}

void require_same(const TailTables& a, const TailTables& b) {
  require_same(a.lift, b.lift);
  require_same(a.drag, b.drag);
  require_same(a.pitching_moment, b.pitching_moment);
  require_same(a.hinge_moment, b.hinge_moment);
  require_same(a.eta, b.eta);
}

// Writes `out` with the root attributes of `in`, one of them changed, and no groups (the
// tailsim HDF5 layer only writes whole files, so the file cannot be edited in place).
void rewrite_attribute(const fs::path& in, const fs::path& out, const std::string& key,
                       const std::string& value) {
  hdf5::write_file(out, Publish::replace, [&](const hdf5::Group& root) {
    const hdf5::File src = hdf5::File::open(in);
    const hdf5::Group sroot = src.root();
    for (const char* k : {"schema", "version", "name", "description", "kind", "source_notes"})
      root.write_string_attribute(k, k == key ? value : sroot.read_string_attribute(k));
    for (const char* k :
         {"wing_area", "wing_span", "wing_chord", "tail_area", "tail_span", "tail_chord",
          "tail_arm", "tail_incidence", "elevator_area", "elevator_chord", "downwash_lag_length"})
      root.write_double_attribute(k, sroot.read_double_attribute(k));
  });
}

}  // namespace

TEST_CASE("aero database: HDF5 round trip is bit-exact", "[aero_database]") {
  const TempDir dir;
  const Parts parts;
  const AeroDatabase db = parts.make();
  const fs::path file = dir.path() / "db.h5";
  write_aero_database(file, db, Publish::no_clobber);
  const AeroDatabase back = read_aero_database(file);

  CHECK(back.identity().name == db.identity().name);
  CHECK(back.identity().description == db.identity().description);
  CHECK(back.identity().kind == DatabaseKind::reference);
  CHECK(back.identity().source_notes == db.identity().source_notes);
  const std::vector<double> g1{db.wing().area,
                               db.wing().span,
                               db.wing().chord,
                               db.tail_geometry().area,
                               db.tail_geometry().span,
                               db.tail_geometry().chord,
                               db.tail_geometry().arm,
                               db.tail_geometry().incidence,
                               db.tail_geometry().elevator_area,
                               db.tail_geometry().elevator_chord,
                               db.tail_geometry().downwash_lag_length};
  const std::vector<double> g2{back.wing().area,
                               back.wing().span,
                               back.wing().chord,
                               back.tail_geometry().area,
                               back.tail_geometry().span,
                               back.tail_geometry().chord,
                               back.tail_geometry().arm,
                               back.tail_geometry().incidence,
                               back.tail_geometry().elevator_area,
                               back.tail_geometry().elevator_chord,
                               back.tail_geometry().downwash_lag_length};
  CHECK(same_bits(g1, g2));
  const WingBodyTables &a = db.wing_body(), &b = back.wing_body();
  require_same(a.cx, b.cx);
  require_same(a.cz, b.cz);
  require_same(a.cm, b.cm);
  require_same(a.cz_q, b.cz_q);
  require_same(a.cm_q, b.cm_q);
  require_same(a.cm0_trim_bias, b.cm0_trim_bias);
  require_same(db.tail(IceState::clean), back.tail(IceState::clean));
  require_same(db.tail(IceState::iced), back.tail(IceState::iced));
  require_same(db.downwash().epsilon, back.downwash().epsilon);
  require_same(db.downwash().depsilon_dalpha, back.downwash().depsilon_dalpha);
  const LateralTables &la = db.lateral(), &lb = back.lateral();
  for (auto m : {&LateralTables::cy_beta, &LateralTables::cy_p, &LateralTables::cy_r,
                 &LateralTables::cy_aileron, &LateralTables::cy_rudder, &LateralTables::cl_beta,
                 &LateralTables::cl_p, &LateralTables::cl_r, &LateralTables::cl_aileron,
                 &LateralTables::cl_rudder, &LateralTables::cn_beta, &LateralTables::cn_p,
                 &LateralTables::cn_r, &LateralTables::cn_aileron, &LateralTables::cn_rudder})
    require_same(la.*m, lb.*m);

  // The layout of docs/aero-database.md: groups and root attributes.
  const hdf5::File f = hdf5::File::open(file);
  const hdf5::Group root = f.root();
  CHECK(root.read_string_attribute("schema") == "tailsim-aero-database");
  CHECK(root.read_string_attribute("version") == "1.0");
  CHECK(root.children() ==
        std::vector<std::string>{"downwash", "eta_t", "lateral", "tail", "wing_body"});
  CHECK(root.open_group("tail").children() == std::vector<std::string>{"clean", "iced"});
  CHECK(root.open_group("eta_t").children() ==
        std::vector<std::string>{"eta_t_clean", "eta_t_iced"});
  // The clean and iced tail tables differ, so a swap would show.
  CHECK_FALSE(
      same_bits(back.tail(IceState::clean).lift.values(), back.tail(IceState::iced).lift.values()));

  // no_clobber refuses to overwrite a released file.
  CHECK_THROWS_AS(write_aero_database(file, db, Publish::no_clobber), InputError);
}

TEST_CASE("aero database: mass properties round trip, or are not recorded", "[aero_database]") {
  const TempDir dir;
  Parts parts;
  const fs::path none = dir.path() / "none.h5";
  write_aero_database(none, parts.make(), Publish::replace);
  CHECK_FALSE(read_aero_database(none).mass_properties());  // an older file: not recorded
  CHECK_FALSE(hdf5::File::open(none).root().exists("mass_properties"));

  // Seed Table 3.1's low weight, in SI (docs/simulator.md), with a c.g. that is not.
  parts.mass = AircraftMassProperties{
      9943.0 * 0.45359237,         26189.0, 33459.0, 47918.0, 1490.0, CgLocation{6.1, -0.25},
      "seed Table 3.1, low weight"};
  const fs::path file = dir.path() / "mass.h5";
  write_aero_database(file, parts.make(), Publish::replace);
  const std::optional<AircraftMassProperties> back = read_aero_database(file).mass_properties();
  REQUIRE(back);
  CHECK(*back == *parts.mass);  // every double bit for bit, the source text
  // The layout of docs/aero-database.md "Mass properties".
  const hdf5::Group g = hdf5::File::open(file).root().open_group("mass_properties");
  CHECK(g.attribute_names() == std::vector<std::string>{"cg_station", "cg_waterline", "ixx", "ixz",
                                                        "iyy", "izz", "mass", "source"});
  CHECK(g.read_double_attribute("mass") == 9943.0 * 0.45359237);
  CHECK(g.read_string_attribute("source") == "seed Table 3.1, low weight");

  parts.mass->cg.reset();
  write_aero_database(file, parts.make(), Publish::replace);
  CHECK_FALSE(read_aero_database(file).mass_properties()->cg);

  const auto refused = [&parts](auto change, const std::string& text) {
    Parts p = parts;
    change(*p.mass);
    try {
      p.make();
      FAIL("accepted: " << text);
    } catch (const InputError& e) {
      CHECK(e.where().channel == "/mass_properties");
      CHECK_THAT(e.problem(), Contains(text));
    }
  };
  refused([](AircraftMassProperties& m) { m.mass = 0.0; }, "mass");
  refused([](AircraftMassProperties& m) { m.iyy = std::nan(""); }, "Iyy");
  // 40000^2 = 1.6e9 > Ixx Izz = 26189 x 47918 = 1.25e9.
  refused([](AircraftMassProperties& m) { m.ixz = 40000.0; }, "positive definite");
  refused([](AircraftMassProperties& m) { m.source.clear(); }, "where they come from");
  refused([](AircraftMassProperties& m) { m.cg = CgLocation{INFINITY, 0.0}; }, "c.g.");
}

TEST_CASE("aero database: construction validates names, units and axes", "[aero_database]") {
  const auto fails = [](Parts p, const std::string& channel, const std::string& text) {
    try {
      p.make();
      FAIL("no InputError");
    } catch (const InputError& e) {
      CHECK(e.where().channel == channel);
      CHECK_THAT(e.what(), Contains(text));
    }
  };
  REQUIRE_NOTHROW(Parts().make());

  Parts p;
  p.wb.cz = table("CZ", "1", {alpha(), flap(), thrust()}, 1);
  fails(p, "/wing_body/CZ_wb", "named 'CZ'");

  p = Parts();
  p.wb.cm_q = table("Cmq_wb", "1", {alpha(), flap()}, 1);
  fails(p, "/wing_body/Cmq_wb", "values are in '1', the schema says '1/rad'");

  p = Parts();  // axes in the wrong order
  p.wb.cx = table("CX_wb", "1", {alpha(), thrust(), flap()}, 1);
  fails(p, "/wing_body/CX_wb", "axis 2 is 'thrust_coefficient'");

  p = Parts();  // degrees instead of radians
  p.iced.lift =
      table("CL_t", "1", {axis("alpha_tail", "deg", {-10, 0}), axis("elevator", "rad", {0.0})}, 1);
  fails(p, "/tail/iced/CL_t", "axis 1 is 'alpha_tail' [deg]");

  p = Parts();  // the clean eta table given to the iced tail
  p.iced.eta = p.clean.eta;
  fails(p, "/eta_t/eta_t_iced", "named 'eta_t_clean'");

  p = Parts();  // downwash without the airspeed axis
  p.dw.epsilon = table("epsilon", "rad", {alpha(), flap(), thrust()}, 1);
  fails(p, "/downwash/epsilon", "3 axes, the schema 4");

  p = Parts();
  p.lat.cn_rudder = table("Cn_da", "1/rad", {alpha(), flap()}, 1);
  fails(p, "/lateral/Cn_dr", "named 'Cn_da'");

  p = Parts();
  p.wing.chord = 0.0;
  fails(p, "/@wing_chord", "not finite and > 0");
  p = Parts();
  p.tail.area = -1.0;
  fails(p, "/@tail_area", "not finite and >= 0");
  p = Parts();
  p.tail.incidence = NAN;
  fails(p, "/@tail_incidence", "not finite");
  p = Parts();
  p.tail.area = 0.0;  // no tail is a valid database
  CHECK_NOTHROW(p.make());
}

TEST_CASE("aero database: reader refuses another schema or major version", "[aero_database]") {
  const TempDir dir;
  const fs::path good = dir.path() / "good.h5";
  write_aero_database(good, Parts().make(), Publish::no_clobber);

  const auto read_error = [&](const std::string& key, const std::string& value) {
    const fs::path bad = dir.path() / ("bad_" + key + ".h5");
    rewrite_attribute(good, bad, key, value);
    try {
      read_aero_database(bad);
    } catch (const InputError& e) {
      CHECK(e.where().file == bad.string());
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(read_error("version", "2.0"), Contains("version '2.0' is not readable"));
  CHECK_THAT(read_error("version", "x"), Contains("version 'x' is not readable"));
  CHECK_THAT(read_error("schema", "tailsim-table"), Contains("not a tailsim aerodynamic database"));
  CHECK_THAT(read_error("kind", "truth"), Contains("unknown database kind 'truth'"));
  // A newer minor version of the same major is read (its additions are ignored); the copy
  // lacks the groups, so the reader gets past the version check to the missing group.
  CHECK_THAT(read_error("version", "1.7"), Contains("wing_body"));
}

TEST_CASE("table envelopes round-trip through the file, and a file without them reads") {
  const TempDir dir;
  Parts p;
  const TableEnvelope cx{
      "flight test: hand-made",
      {{"alpha", "rad", -0.1, 0.2},
       {"flap", "rad", 0.0, 0.0},
       {"thrust_coefficient", "1", 0.0, 0.14},
       {"airspeed", "m/s", 45.0, 80.0}},
      {{"extrapolated: lift_extension", "estimated", "estimated", "extrapolated: lift_extension"},
       {"estimated", "extrapolated: highest_tested_flap"},
       {"estimated", "estimated", "estimated"}}};
  const AeroDatabase with(p.id, p.wing, p.tail, p.wb, p.clean, p.iced, p.dw, p.lat,
                          {{"/wing_body/CX_wb", cx}});
  const fs::path file = dir.path() / "with.h5";
  write_aero_database(file, with, Publish::replace);
  const AeroDatabase back = read_aero_database(file);
  REQUIRE(back.envelope().size() == 1);
  CHECK(back.envelope()[0].first == "/wing_body/CX_wb");
  CHECK(back.envelope()[0].second == cx);
  // The publisher's valid range is the covered one, clamped to the breakpoints (alpha's
  // -0.1..0.2 lies inside -0.2..0.35; flap's one value is the first breakpoint).
  const hdf5::File h = hdf5::File::open(file);
  const hdf5::Dataset ds = h.root().open_dataset("wing_body/CX_wb");
  CHECK(ds.read_doubles_attribute("valid_range_0") == std::vector<double>{-0.1, 0.2});
  CHECK(ds.read_doubles_attribute("valid_range_1") == std::vector<double>{0.0, 0.0});
  CHECK_FALSE(h.root().open_dataset("wing_body/CZ_wb").has_attribute("envelope_source"));

  // A file written without envelopes (all files before them) reads with none.
  const fs::path old = dir.path() / "old.h5";
  write_aero_database(old, p.make(), Publish::replace);
  CHECK(read_aero_database(old).envelope().empty());
}

TEST_CASE("an envelope for an unknown table or of the wrong shape is refused") {
  Parts p;
  const TableEnvelope bad{"x", {}, {{"estimated"}}};
  CHECK_THROWS_WITH(AeroDatabase(p.id, p.wing, p.tail, p.wb, p.clean, p.iced, p.dw, p.lat,
                                 {{"/wing_body/CY", bad}}),
                    Contains("a table the schema has not"));
  CHECK_THROWS_WITH(AeroDatabase(p.id, p.wing, p.tail, p.wb, p.clean, p.iced, p.dw, p.lat,
                                 {{"/eta_t/eta_t_iced", bad}}),
                    Contains("statuses for 1 axes, the table has 2"));
}
