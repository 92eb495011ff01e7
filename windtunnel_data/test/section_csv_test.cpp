#include "windtunnel_data/section_csv.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "core/units.h"
#include "flight_data/test/test_support.h"
#include "windtunnel_data/test/section_test_files.h"

namespace tailsim::windtunnel_data {
namespace {

using Catch::Matchers::Contains;
using flight_data::test::input_error_from;
using flight_data::test::plain_ascii;
using namespace std::string_literals;
using flight_data::test::TempDir;
using test::file;
using test::row;
using test::run;

InputError error_reading(const std::string& content) {
  const TempDir dir;
  const auto path = dir.write("runs.csv", content);
  return input_error_from([&] { read_section_csv(path); });
}

TEST_CASE("section CSV values are converted to SI as read", "[section_csv]") {
  const TempDir dir;
  const std::string content =
      "# schema: tailsim-section-data 1.0\n"
      "# title: two points\n# source: hand-written\n# date: 1998\n"
      "# comment lines without a colon are ignored\n"
      "alpha_rad,Cl_1,Cd_1,Cm_1,Ch_1,run,facility,section,ice,speed_m/s,reynolds_1,elevator_deg\n"
      "-0.1,-0.5,0.01,0.02,0.03,r1,OSU,section1,LEWICE,51.4444,4.8e6,-20\n"
      " 0.1 ,0.5,0.01,0.02,0.03,r1,OSU,section1,LEWICE,51.4444,4.8e6,-20\r\n";
  const SectionDataSet data = read_section_csv(dir.write("a.csv", content));
  REQUIRE(data.runs.size() == 1);
  const SectionRun& r = data.runs[0];
  CHECK(data.title == "two points");
  CHECK(r.provenance.source == "hand-written");
  CHECK(r.provenance.date == "1998");
  CHECK_FALSE(r.provenance.synthetic);
  CHECK(r.id == "r1");
  CHECK(r.ice == "LEWICE");
  // Exact conversions: one multiplication each, within 1 ulp.
  CHECK(r.elevator == Approx(-20 * units::kDegree).epsilon(1e-15));
  CHECK(r.speed == 51.4444);
  CHECK(r.alpha == std::vector<double>{-0.1, 0.1});
  CHECK(r.cl == std::vector<double>{-0.5, 0.5});
}

TEST_CASE("section CSV round trip keeps 6 significant digits", "[section_csv]") {
  SectionRun r;
  r.id = "lewice_100kt_m20";
  r.facility = "OSU 7x10 LSWT";
  r.section = "section1";
  r.ice = "S&C";
  r.speed = 100 * units::kKnot;
  r.reynolds = 4.8e6;
  r.elevator = units::deg_to_rad(-20);
  r.provenance = {"model", "2026", true, "gen", 42};
  r.alpha = {-0.1, 0.0, 0.123456789};
  r.cl = {-1.234567891, 0.0, 0.987654321};
  r.cd = {0.01, 0.02, 0.03};
  r.cm = {-0.05, 0.0, 0.05};
  r.ch = {0.1, 0.2, 0.3};
  const SectionDataSet original{"title, with a comma", {r}};
  const TempDir dir;
  const auto path = dir.path() / "rt.csv";
  write_section_csv(path, original);
  const SectionDataSet back = read_section_csv(path);
  REQUIRE(back.runs.size() == 1);
  const SectionRun& b = back.runs[0];
  CHECK(back.title == original.title);
  CHECK(b.provenance == r.provenance);
  CHECK(b.id == r.id);
  CHECK(b.ice == r.ice);
  // Printed to 6 significant digits: relative rounding up to 5e-6 (plus the unit
  // conversion's ulp).
  CHECK(b.speed == Approx(r.speed).epsilon(5e-6));
  CHECK(b.elevator == Approx(r.elevator).epsilon(5e-6));
  for (std::size_t k = 0; k < r.alpha.size(); ++k) {
    CHECK(b.alpha[k] == Approx(r.alpha[k]).epsilon(5e-6).margin(1e-300));
    CHECK(b.cl[k] == Approx(r.cl[k]).epsilon(5e-6).margin(1e-300));
    CHECK(b.ch[k] == Approx(r.ch[k]).epsilon(5e-6));
  }
}

TEST_CASE("the CSV writer refuses what it cannot write", "[section_csv]") {
  SectionRun a;
  a.id = "a,b";
  const TempDir dir;
  CHECK_THROWS_AS(write_section_csv(dir.path() / "x.csv", SectionDataSet{"", {a}}),
                  std::invalid_argument);
  SectionRun b, c;
  b.id = "b";
  c.id = "c";
  c.provenance.synthetic = true;
  CHECK_THROWS_AS(write_section_csv(dir.path() / "y.csv", SectionDataSet{"", {b, c}}),
                  std::invalid_argument);
  CHECK_FALSE(std::filesystem::exists(dir.path() / "y.csv"));
}

TEST_CASE("an unknown unit is refused naming column and unit", "[section_csv]") {
  std::string content = file(test::complete_runs());
  content.replace(content.find("speed_kt"), 8, "speed_furlong/fortnight");
  const InputError e = error_reading(content);
  CHECK(e.where().line == 2);
  CHECK(e.where().column == 5);
  CHECK_THAT(e.problem(), Contains("unknown unit 'furlong/fortnight'"));
}

TEST_CASE("a unit of the wrong kind is refused", "[section_csv]") {
  std::string content = file(test::complete_runs());
  content.replace(content.find("alpha_deg"), 9, "alpha_ft");
  const InputError e = error_reading(content);
  CHECK(e.where().column == 8);
  CHECK(e.where().channel == "alpha");
  CHECK_THAT(e.problem(), Contains("expected a unit of rad"));
}

TEST_CASE("a non-numeric cell is refused with line and column", "[section_csv]") {
  const InputError e =
      error_reading(file(row("b0", "baseline", 0, -2) +
                         "b0,OSU 7x10 LSWT,section1,baseline,100,4.8e6,0,zero,0,0.01,0.02,0.03\n"));
  CHECK(e.where().line == 4);
  CHECK(e.where().column == 8);
  CHECK_THAT(e.problem(), Contains("'zero' is not a number"));
}

TEST_CASE("a row of the wrong width is refused", "[section_csv]") {
  const InputError e = error_reading(
      file(row("b0", "baseline", 0, -2) + "b0,OSU 7x10 LSWT,section1,baseline,100,4.8e6,0,0,0\n"));
  CHECK(e.where().line == 4);
  CHECK_THAT(e.problem(), Contains("row has 9 cells, the header 12"));
}

TEST_CASE("another major schema version is refused", "[section_csv]") {
  const InputError e = error_reading(file(test::complete_runs(), "2.0"));
  CHECK(e.where().line == 1);
  CHECK_THAT(e.problem(), Contains("version 2.0 is not supported"));
  // A newer minor version of 1 is read.
  const TempDir dir;
  CHECK(read_section_csv(dir.write("ok.csv", file(test::complete_runs(), "1.7"))).runs.size() == 4);
}

TEST_CASE("a file without schema line is refused", "[section_csv]") {
  const std::string content = file(test::complete_runs());
  const InputError e = error_reading(content.substr(content.find('\n') + 1));
  CHECK_THAT(e.problem(), Contains("schema"));
}

TEST_CASE("unknown, missing and repeated columns are refused", "[section_csv]") {
  std::string content = file(test::complete_runs());
  content.replace(content.find("Ch_1"), 4, "Cn_1");
  CHECK_THAT(error_reading(content).problem(), Contains("unknown column 'Cn_1'"));
  content = file(test::complete_runs());
  content.replace(content.find("Ch_1"), 4, "Cm_1");
  CHECK_THAT(error_reading(content).problem(), Contains("column 'Cm_1' twice"));
}

TEST_CASE("a condition that changes within a run is refused", "[section_csv]") {
  const InputError e =
      error_reading(file(row("b0", "baseline", 0, -2) + row("b0", "baseline", 5, 0)));
  CHECK(e.where().line == 4);
  CHECK(e.where().column == 7);
  CHECK_THAT(e.problem(), Contains("elevator changes within run 'b0'"));
}

TEST_CASE("bad metadata is refused", "[section_csv]") {
  const std::string body = std::string(test::kHeader) + test::complete_runs();
  CHECK_THAT(error_reading("# schema: tailsim-section-data 1.0\n# colour: red\n" + body).problem(),
             Contains("unknown metadata key 'colour'"));
  CHECK_THAT(
      error_reading("# schema: tailsim-section-data 1.0\n# synthetic: maybe\n" + body).problem(),
      Contains("not true or false"));
  CHECK_THAT(error_reading("# schema: tailsim-section-data 1.0\n# seed: -1\n" + body).problem(),
             Contains("seed '-1'"));
}

TEST_CASE("a '#' line after the header is refused", "[section_csv]") {
  const InputError e = error_reading(file(run("b0", "baseline", 0) + "# late: metadata\n"));
  CHECK(e.where().line == 6);
  CHECK_THAT(e.fix(), Contains("before the header"));
}

TEST_CASE("the writers check the data first", "[section_csv]") {
  SectionRun r;
  r.id = "r";
  r.speed = 50.0;
  r.alpha = {0.1, 0.0};  // decreasing
  r.cl = r.cd = r.cm = r.ch = {0.0, 0.0};
  const TempDir dir;
  const InputError e = input_error_from([&] {
    write_section_csv(dir.path() / "w.csv", SectionDataSet{"", {r}});
  });
  CHECK(e.where().channel == "r");
  CHECK_THAT(e.problem(), Contains("does not increase"));
  CHECK_FALSE(std::filesystem::exists(dir.path() / "w.csv"));
}

TEST_CASE("a UTF-8 byte-order mark is dropped, a UTF-16 file refused", "[section_csv]") {
  const TempDir dir;
  const std::string content = file(test::complete_runs());
  const SectionDataSet plain = read_section_csv(dir.write("plain.csv", content));
  // The mark sits before '# schema:', which must still be recognised.
  const SectionDataSet bom = read_section_csv(dir.write("bom.csv", "\xEF\xBB\xBF" + content));
  REQUIRE(bom.runs.size() == plain.runs.size());
  CHECK(bom.runs[0].id == plain.runs[0].id);
  CHECK(bom.runs[3].cl == plain.runs[3].cl);

  const InputError e = error_reading("\xFF\xFE#\0 \0s\0"s);
  CHECK(e.where().line == 1);
  CHECK(e.problem() == "the file is UTF-16 text (it starts with a UTF-16 byte-order mark)");
}

TEST_CASE("section CSV messages never echo raw bytes of the file", "[section_csv]") {
  // A number cell, a run id in a later message, a header cell, a metadata value.
  const InputError number = error_reading(
      file(row("b0", "baseline", 0, -2) +
           "b0,OSU 7x10 LSWT,section1,baseline,100,4.8e6,0,\x01\x02,0,0.01,0.02,0.03\n"));
  CHECK(number.problem() == "'\\x01\\x02' is not a number");
  CHECK(plain_ascii(number.what()));

  const InputError id =
      error_reading(file(row("b\x1b[0", "baseline", 0, -2) + row("b\x1b[0", "baseline", 5, 0)));
  CHECK(id.problem() == "elevator changes within run 'b\\x1b[0'");
  CHECK(plain_ascii(id.what()));

  std::string header = file(test::complete_runs());
  header.replace(header.find("Ch_1"), 4, "C\0h\xc3_1"s);
  const InputError column = error_reading(header);
  CHECK(column.problem() == "unknown column 'C\\x00h\\xc3_1'");
  CHECK(column.where().channel == "C\\x00h\\xc3_1");
  CHECK(plain_ascii(column.what()));

  std::string unit = file(test::complete_runs());
  unit.replace(unit.find("speed_kt"), 8, "speed_kt\x7f");
  const InputError bad_unit = error_reading(unit);
  CHECK(bad_unit.problem() ==
        "unknown unit 'kt\\x7f' of column 'speed_kt\\x7f': unexpected '\\x7f'");
  CHECK(plain_ascii(bad_unit.what()));

  const InputError seed = error_reading("# schema: tailsim-section-data 1.0\n# seed: \x07" +
                                        std::string(200, '9') + "\n" + std::string(test::kHeader));
  CHECK(seed.problem() ==
        "seed '\\x07" + std::string(56, '9') + "...' is not a non-negative integer");
}

}  // namespace
}  // namespace tailsim::windtunnel_data
