#include "flight_data/csv_reader.h"

#include <catch2/catch.hpp>

#include <limits>
#include <string>

#include "flight_data/test/test_support.h"

namespace tailsim::flight_data {
namespace {

using test::input_error_from;
using test::kRequiredHeader;
using test::plain_ascii;
using test::required_rows;
using test::TempDir;

// One rounding in value * scale: the SI value is within 1 ulp of the exact product.
constexpr double kOneRounding = 2 * std::numeric_limits<double>::epsilon();

TEST_CASE("read_csv reads values into SI with their source units", "[csv]") {
  const TempDir dir;
  const auto path = dir.write("good.csv",
                              "# source: hand-written\n"
                              "# aircraft: Twin Otter\n"
                              "# maneuver: 17\n"
                              "# test_date: 14Feb02\n"
                              "# description: rudder doublet\n" +
                                  std::string(kRequiredHeader) + required_rows(6));
  const Maneuver m = read_csv(path);
  CHECK(m.samples() == 6);
  // Times are printed decimals (0.02 k); the steps carry a few ulp of 0.1 at most.
  CHECK(m.sample_interval_s() == Approx(0.02).epsilon(1e-12));
  CHECK(m.rate_hz() == Approx(50.0).epsilon(1e-12));
  CHECK(m.duration_s() == Approx(0.1).epsilon(1e-12));

  REQUIRE(m.channels().size() == 15);
  CHECK(m.channels()[0].name == "t");
  CHECK(m.channels()[1].name == "V");
  CHECK(m.channels()[1].unit.text == "ft/s");
  // Exact definitions: ft = 0.3048 m, deg = pi/180 rad, g = 9.80665 m/s^2, so
  // 100 ft/s = 30.48 m/s, 2 deg = 0.034906585039886591 rad, 0.01 g = 0.0980665 m/s^2.
  CHECK(m.values("V")[3] == Approx(30.48).epsilon(kOneRounding));
  CHECK(m.values("alpha")[0] == Approx(0.034906585039886591).epsilon(kOneRounding));
  CHECK(m.values("ax")[5] == Approx(0.0980665).epsilon(kOneRounding));
  CHECK(m.values("p")[0] == Approx(0.5 * 0.017453292519943295).epsilon(kOneRounding));
  CHECK(m.channel("V").in_source_unit()[2] == Approx(100.0).epsilon(2 * kOneRounding));

  const Metadata& md = m.metadata();
  CHECK(md.source_file == path.string());
  CHECK(md.aircraft == "Twin Otter");
  CHECK(md.maneuver_id == "17");
  CHECK(md.test_date == "14Feb02");
  CHECK(md.description == "rudder doublet");
  REQUIRE(md.other.size() == 1);
  CHECK(md.other[0] == std::pair<std::string, std::string>("source", "hand-written"));
  CHECK_FALSE(md.configuration.ice.has_value());
  CHECK(!md.mass_properties);
  CHECK(!md.reference_geometry);
}

TEST_CASE("read_csv splits header cells at the last underscore", "[csv]") {
  const TempDir dir;
  std::string header(kRequiredHeader);
  header.pop_back();
  const auto path = dir.write("split.csv", header + ",ax_meas_g,CX_1,my_probe_psi\n" +
                                               "0,100,2,1,0.5,-0.5,0.25,10,3,0.01,0.02,-1,"
                                               "-1.5,0.75,0.1,0.5,0.25,2\n"
                                               "0.02,100,2,1,0.5,-0.5,0.25,10,3,0.01,0.02,-1,"
                                               "-1.5,0.75,0.1,0.5,0.25,2\n");
  const Maneuver m = read_csv(path);
  CHECK(m.channel("ax_meas").unit.text == "g");
  CHECK(m.values("ax_meas")[0] == Approx(0.5 * 9.80665).epsilon(kOneRounding));
  CHECK(m.channel("CX").unit.dimension == units::dim::kNone);
  CHECK(m.values("CX")[1] == 0.25);
  // Unknown channels are kept with their unit: 1 psi = 6894.757293168361 Pa (NIST SP 811).
  CHECK(m.values("my_probe")[0] == Approx(2 * 6894.757293168361).epsilon(1e-15));
}

TEST_CASE("read_csv tolerates CRLF, blank lines, blanks around cells, '+' and comments", "[csv]") {
  const TempDir dir;
  std::string header(kRequiredHeader);
  header.pop_back();
  const auto path = dir.write(
      "crlf.csv", "# plain comment without a key\r\n\r\n" + header + "\r\n" +
                      " 0 , +100,2,1,0.5,-0.5,0.25,10,3,0.01,0.02,-1,-1.5,0.75,0.1\r\n\r\n"
                      "0.02,100,2,1,0.5,-0.5,0.25,10,3,0.01,0.02,-1,-1.5,0.75,0.1\r\n"
                      "0.04,100,2,1,0.5,-0.5,0.25,10,3,0.01,0.02,-1,-1.5,0.75,nan\r\n");
  const InputError e = input_error_from([&] { read_csv(path); });
  // Line 7 counts the comment and blank lines; column 15 is rudder.
  CHECK(e.where().line == 7u);
  CHECK(e.where().column == 15u);
  CHECK(e.where().channel == "rudder");
  CHECK_THAT(e.what(), Catch::Matchers::Contains("NaN"));
}

TEST_CASE("read_csv refuses empty files, comment-only files and a header without rows", "[csv]") {
  const TempDir dir;
  const InputError empty = input_error_from([&] { read_csv(dir.write("e.csv", "")); });
  CHECK(empty.where().file == (dir.path() / "e.csv").string());
  CHECK(empty.problem() == "the file is empty");

  const InputError comments =
      input_error_from([&] { read_csv(dir.write("c.csv", "# source: x\n\n")); });
  CHECK(comments.problem() == "the file has no header line");

  const InputError header_only = input_error_from(
      [&] { read_csv(dir.write("h.csv", "# source: x\n" + std::string(kRequiredHeader))); });
  CHECK(header_only.where().line == 2u);
  CHECK(header_only.problem() == "the file has a header but no data rows");

  const InputError one_row = input_error_from(
      [&] { read_csv(dir.write("one.csv", std::string(kRequiredHeader) + required_rows(1))); });
  CHECK_THAT(one_row.what(), Catch::Matchers::Contains("at least two samples"));

  const InputError missing = input_error_from([&] { read_csv(dir.path() / "no_such_file.csv"); });
  CHECK(missing.where().file == (dir.path() / "no_such_file.csv").string());
}

TEST_CASE("read_csv refuses header cells without a unit", "[csv]") {
  const TempDir dir;
  for (const std::string bad : {"alpha", "alpha_", "_deg", ""}) {
    const auto path = dir.write("u.csv", "t_s," + bad + "\n0,1\n0.02,1\n");
    const InputError e = input_error_from([&] { read_csv(path); });
    CHECK(e.where().file == path.string());
    CHECK(e.where().line == 1u);
    CHECK(e.where().column == 2u);
    CHECK(e.problem() ==
          "header cell '" + bad + "' has no unit; columns are named " + "<channel>_<unit>");
  }
}

TEST_CASE("read_csv refuses duplicate columns", "[csv]") {
  const TempDir dir;
  const auto path = dir.write("dup.csv", "t_s,alpha_deg,alpha_rad\n0,1,1\n0.02,1,1\n");
  const InputError e = input_error_from([&] { read_csv(path); });
  CHECK(e.where().line == 1u);
  CHECK(e.where().column == 3u);
  CHECK(e.where().channel == "alpha");
  CHECK(e.problem() == "channel 'alpha' already names column 2");
}

TEST_CASE("read_csv names the column and unit of an unknown unit", "[csv]") {
  const TempDir dir;
  const auto path = dir.write("unit.csv", "# source: x\nt_s,V_furlong/s\n0,1\n0.02,1\n");
  const InputError e = input_error_from([&] { read_csv(path); });
  CHECK(e.where().file == path.string());
  CHECK(e.where().line == 2u);
  CHECK(e.where().column == 2u);
  CHECK(e.where().channel == "V");
  CHECK_THAT(e.what(), Catch::Matchers::Contains("unknown unit 'furlong/s'"));
}

TEST_CASE("read_csv names the line and column of a non-numeric or empty cell", "[csv]") {
  const TempDir dir;
  const auto path = dir.write("nn.csv", "t_s,alpha_deg,q_deg/s\n0,1,2\n0.02,1;5,2\n");
  const InputError e = input_error_from([&] { read_csv(path); });
  CHECK(e.where().line == 3u);
  CHECK(e.where().column == 2u);
  CHECK(e.where().channel == "alpha");
  CHECK(e.problem() == "'1;5' is not a number");

  const auto comma_decimal = dir.write("de.csv", "t_s,alpha_deg\n0,1\n0.02,\n");
  const InputError empty = input_error_from([&] { read_csv(comma_decimal); });
  CHECK(empty.where().line == 3u);
  CHECK(empty.where().column == 2u);
  CHECK(empty.problem() == "the cell is empty");
}

TEST_CASE("read_csv refuses rows of the wrong width and says a short last row is truncation",
          "[csv]") {
  const TempDir dir;
  const auto wide = dir.write("w.csv", "t_s,alpha_deg\n0,1\n0.02,1,7\n0.04,1\n");
  const InputError e = input_error_from([&] { read_csv(wide); });
  CHECK(e.where().line == 3u);
  CHECK(e.problem() == "the row has 3 cells but the header has 2");

  const auto short_middle = dir.write("s.csv", "t_s,alpha_deg\n0,1\n0.02\n0.04,1\n");
  CHECK(input_error_from([&] { read_csv(short_middle); }).problem() ==
        "the row has 1 cells but the header has 2");

  const auto truncated =
      dir.write("t.csv", std::string(kRequiredHeader) + required_rows(3) + "0.06,100,2,1,0.5,-0.");
  const InputError cut = input_error_from([&] { read_csv(truncated); });
  CHECK(cut.where().file == truncated.string());
  CHECK(cut.where().line == 5u);
  CHECK(cut.problem() ==
        "the last row has 6 cells but the header has 15: the file looks truncated");
}

TEST_CASE("read_csv drops a UTF-8 byte-order mark and refuses UTF-16", "[csv]") {
  const TempDir dir;
  const std::string body =
      "# aircraft: Twin Otter\n" + std::string(kRequiredHeader) + required_rows(3);
  const Maneuver plain = read_csv(dir.write("plain.csv", body));
  // "UTF-8 with BOM", as spreadsheet programs save CSV: the mark is not part of the first
  // line, here a metadata line; with no metadata, of the header's first cell.
  const Maneuver bom = read_csv(dir.write("bom.csv", "\xEF\xBB\xBF" + body));
  CHECK(bom.metadata().aircraft == "Twin Otter");
  CHECK(bom.channels()[0].name == "t");
  CHECK(bom.channels().size() == plain.channels().size());
  const Maneuver bom_header = read_csv(dir.write(
      "bom_header.csv", "\xEF\xBB\xBF" + std::string(kRequiredHeader) + required_rows(3)));
  CHECK(bom_header.channels()[0].name == "t");
  CHECK(bom_header.channel("V").si == plain.channel("V").si);

  for (const std::string mark : {"\xFF\xFE", "\xFE\xFF"}) {
    const auto utf16 = dir.write("utf16.csv", mark + std::string("t\0_\0s\0", 6));
    const InputError e = input_error_from([&] { read_csv(utf16); });
    CHECK(e.where().file == utf16.string());
    CHECK(e.problem() == "the file is UTF-16 text (it starts with a UTF-16 byte-order mark)");
    CHECK(e.fix() == "save it as UTF-8 or plain ASCII text");
  }
}

TEST_CASE("read_csv never echoes raw bytes of the file and cuts long cells", "[csv]") {
  const TempDir dir;
  using namespace std::string_literals;
  // A header cell with a NUL and an escape sequence.
  const auto nul = dir.write("nul.csv", "t_s,V\0\x1b[2J_ft/s\n0,1\n0.02,1\n"s);
  const InputError header = input_error_from([&] { read_csv(nul); });
  CHECK(header.where().column == 2u);
  CHECK(header.where().channel.empty());
  CHECK(header.problem() ==
        "header cell 'V\\x00\\x1b[2J_ft/s' holds control characters or bytes that are not "
        "UTF-8 text");
  CHECK(plain_ascii(header.what()));
  // A cell of binary bytes.
  const auto cell = dir.write("cell.csv", "t_s,alpha_deg\n0,1\n0.02,\x01\xff\xfe\n");
  const InputError number = input_error_from([&] { read_csv(cell); });
  CHECK(number.problem() == "'\\x01\\xff\\xfe' is not a number");
  CHECK(plain_ascii(number.what()));
  // An unknown unit with a control byte (in a metadata key: a header cell with one is
  // refused as above): the unit parser's reason quotes the byte escaped too.
  const auto unit = dir.write(
      "unit.csv", "# mass_slug\x01: 339\n" + std::string(kRequiredHeader) + required_rows(3));
  const InputError bad_unit = input_error_from([&] { read_csv(unit); });
  CHECK(bad_unit.problem() == "unknown unit 'slug\\x01': unexpected '\\x01'");
  CHECK(plain_ascii(bad_unit.what()));
  // Metadata values are quoted the same way.
  const auto ice = dir.write(
      "ice.csv", "# ice: \x1b[31mred\n" + std::string(kRequiredHeader) + required_rows(3));
  const InputError bad_ice = input_error_from([&] { read_csv(ice); });
  CHECK(bad_ice.problem() == "metadata 'ice': '\\x1b[31mred' is not an ice state");
  // A long cell is cut at 60 characters.
  const std::string long_cell(5000, '7');
  const auto wide = dir.write("long.csv", "t_s,alpha_deg\n0,1\n0.02,1x" + long_cell + "\n");
  const InputError cut = input_error_from([&] { read_csv(wide); });
  CHECK(cut.problem() == "'1x" + long_cell.substr(0, 58) + "...' is not a number");
  // A binary file given as CSV: every byte value, lines and all.
  std::string binary;
  for (int k = 0; k < 4096; ++k) binary += static_cast<char>((k * 37) % 256);
  const InputError garbage = input_error_from([&] { read_csv(dir.write("binary.csv", binary)); });
  CHECK(plain_ascii(garbage.what()));
  CHECK(std::string(garbage.what()).size() < 400);
}

}  // namespace
}  // namespace tailsim::flight_data
