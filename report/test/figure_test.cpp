#include "report/figure.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <limits>

#include "tests/temp_dir.h"

namespace tailsim::report {
namespace {

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Figure sine_figure() {
  Series measured{.label = "measured", .style = SeriesStyle::points};
  Series model{.label = "simulated \"RK4\"", .style = SeriesStyle::line};
  for (int k = 0; k <= 50; ++k) {
    const double t = 0.02 * k;
    measured.x.push_back(t);
    measured.y.push_back(std::sin(6.0 * t) + 0.01);
    model.x.push_back(t);
    model.y.push_back(std::sin(6.0 * t));
  }
  return {.title = "alpha_deg history",
          .x_label = "t, s",
          .y_label = "alpha, deg",
          .series = {measured, model}};
}

}  // namespace

TEST_CASE("gnuplot script carries the data to 9 digits and escapes labels") {
  Figure f{.title = "t", .series = {{.label = "a\"b", .x = {0.1, 1.0 / 3.0}, .y = {2.0, -1e-300}}}};
  const std::string script = gnuplot_script(f, "out.svg");
  CHECK(script.find("0.1 2\n") != std::string::npos);
  CHECK(script.find("0.333333333 -1e-300\n") != std::string::npos);
  CHECK(script.find("title \"a\\\"b\"") != std::string::npos);
  CHECK(script.find("noenhanced") != std::string::npos);
}

TEST_CASE("a long line is thinned per pixel column, keeping its extremes and ends") {
  // 100,000 samples of a slow sine with one spike: the spike, the first and the last sample
  // must survive, and the data block holds at most 2 points per bucket (width / 4) + 2.
  Series s{.label = "long"};
  for (int k = 0; k < 100000; ++k) {
    s.x.push_back(1e-3 * k);
    s.y.push_back(std::sin(1e-4 * k));
  }
  s.y[54321] = 7.5;
  const Figure f{.title = "t", .series = {s}, .width_px = 400};
  const std::string script = gnuplot_script(f, "out.svg");
  const auto lines = std::count(script.begin(), script.end(), '\n');
  CHECK(lines < 2 * 100 + 2 + 20);  // + the script's own lines
  CHECK(script.find("54.321 7.5\n") != std::string::npos);
  CHECK(script.find("\n0 0\n") != std::string::npos);
  CHECK(script.find("99.999 ") != std::string::npos);
  // A short line is drawn as given.
  const Figure short_line{.title = "t", .series = {{.label = "s", .x = {0, 1, 2}, .y = {3, 4, 5}}}};
  const std::string two = gnuplot_script(short_line, "out.svg");
  CHECK(two.find("0 3\n1 4\n2 5\n") != std::string::npos);
}

TEST_CASE("a series' colour index fixes its colour, marker and dash, and the y range is honoured") {
  Figure f{.title = "t",
           .series = {{.label = "first", .x = {0, 1}, .y = {0, 1}},
                      {.label = "CT 0.1", .x = {0, 1}, .y = {1, 2}, .colour = 2}}};
  f.y_min = -1.0;
  f.y_max = 3.0;
  const std::string script = gnuplot_script(f, "out.svg");
  CHECK(script.find("lc rgb '#000000' pt 7") != std::string::npos);       // by position: first
  CHECK(script.find("dt 4 lc rgb '#0072b2' pt 9") != std::string::npos);  // fixed: index 2
  CHECK(script.find("set yrange [-1:3]") != std::string::npos);
}

TEST_CASE("figures with mismatched or missing data are refused") {
  CHECK_THROWS_AS(gnuplot_script(Figure{.title = "empty"}, "x.svg"), std::invalid_argument);
  Figure f{.series = {{.label = "s", .x = {0, 1}, .y = {0}}}};
  CHECK_THROWS_AS(gnuplot_script(f, "x.svg"), std::invalid_argument);
  Figure bars{.series = {{.label = "e", .x = {0}, .y = {0}, .style = SeriesStyle::error_bars}}};
  CHECK_THROWS_AS(gnuplot_script(bars, "x.svg"), std::invalid_argument);
}

TEST_CASE("gnuplot renders an SVG with the title and legend, the same bytes every time") {
  const test::TempDir dir;
  const Figure f = sine_figure();
  render_svg(f, dir.path() / "a.svg");
  render_svg(f, dir.path() / "b.svg");
  const std::string a = read(dir.path() / "a.svg");
  CHECK(a.find("<svg") != std::string::npos);
  CHECK(a.find("alpha_deg history") != std::string::npos);
  CHECK(a.find("simulated \"RK4\"") != std::string::npos);  // gnuplot writes the quotes as is
  CHECK(a == read(dir.path() / "b.svg"));
  CHECK(dir.entries() == std::vector<std::filesystem::path>{"a.svg", "b.svg"});  // no scripts left
}

// A PNG by its extension: the signature, and the IHDR's size (bytes 16..23, big-endian) is
// the figure's, drawn by gnuplot's cairo terminal; the same bytes every time.
TEST_CASE("gnuplot renders a PNG of the figure's size, the same bytes every time") {
  const test::TempDir dir;
  Figure f = sine_figure();
  f.width_px = 500;
  f.height_px = 300;
  CHECK(figure_format(dir.path() / "a.png") == FigureFormat::png);
  CHECK(figure_format(dir.path() / "a.svg") == FigureFormat::svg);
  render_figure(f, dir.path() / "a.png");
  render_figure(f, dir.path() / "b.png");
  const std::string a = read(dir.path() / "a.png");
  REQUIRE(a.size() > 24);
  CHECK(a.compare(0, 8, "\x89PNG\r\n\x1a\n", 8) == 0);
  const auto be32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(a[at + i]);
    return v;
  };
  CHECK(be32(16) == 500u);
  CHECK(be32(20) == 300u);
  CHECK(a == read(dir.path() / "b.png"));
  CHECK(dir.entries() == std::vector<std::filesystem::path>{"a.png", "b.png"});
}

TEST_CASE("a figure gnuplot cannot draw raises its message and leaves no file") {
  const test::TempDir dir;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Figure f{.title = "undefined", .series = {{.label = "nan", .x = {nan, nan}, .y = {nan, nan}}}};
  CHECK_THROWS_WITH(render_svg(f, dir.path() / "bad.svg"), Catch::Contains("gnuplot failed"));
  CHECK(dir.entries().empty());
}

}  // namespace tailsim::report
