#include "report/html_report.h"

#include <catch2/catch.hpp>
#include <fstream>
#include <iterator>

#include "tests/temp_dir.h"

namespace tailsim::report {

TEST_CASE("report text is escaped") {
  CHECK(html_escape("a<b & \"c\" 'd'>") == "a&lt;b &amp; &quot;c&quot; &#39;d&#39;&gt;");
  HtmlReport r("CZ & Cm <fit>");
  r.paragraph("<script>");
  const std::string page = r.html();
  CHECK(page.find("<title>CZ &amp; Cm &lt;fit&gt;</title>") != std::string::npos);
  CHECK(page.find("<script>") == std::string::npos);
}

TEST_CASE("report tables need a cell per header column and cells may carry a class") {
  HtmlReport r("t");
  r.table({"channel", "theil_u"}, {{"alpha", "0.031"}});
  CHECK(r.html().find("<tr><td>alpha</td><td>0.031</td></tr>") != std::string::npos);
  CHECK_THROWS_AS(r.table({"a", "b"}, {{"1"}}), std::invalid_argument);
  r.cell_table({"channel", "theil_u"}, {{{"q"}, {"0.2", "bad"}}});
  CHECK(r.html().find("<tr><td>q</td><td class=\"bad\">0.2</td></tr>") != std::string::npos);
}

TEST_CASE("the verdict comes first and the contents list every section") {
  HtmlReport r("Pipeline");
  r.banner(false, "FAILED", {"alpha: Theil U 0.2 > 0.1"});
  r.contents();
  r.heading("Replay validation");
  r.heading("Truth & recovery");
  r.heading("Replay validation");  // a second section of the same name gets its own id
  r.heading("detail", 3);          // not a section
  const std::string page = r.html();
  const auto verdict = page.find("<div id=\"verdict\" class=\"banner fail\"><strong>FAILED");
  const auto nav = page.find("<nav>");
  REQUIRE(verdict != std::string::npos);
  REQUIRE(nav != std::string::npos);
  CHECK(verdict < nav);
  CHECK(page.find("<li><a href=\"#replay-validation\">Replay validation</a></li>") <
        page.find("</nav>"));
  CHECK(page.find("<a href=\"#truth-recovery\">Truth &amp; recovery</a>") != std::string::npos);
  CHECK(page.find("<h2 id=\"replay-validation-2\">") != std::string::npos);
  CHECK(page.find("href=\"#detail\"") == std::string::npos);
  CHECK(page.find("<script") == std::string::npos);
}

TEST_CASE("a PNG figure carries its header's size, and a .png without one is refused") {
  const test::TempDir dir;
  // Signature, IHDR length 13, "IHDR", width 640, height 48 (big-endian).
  const std::string png("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR\0\0\x02\x80\0\0\0\x30\x08\x02\0\0\0", 29);
  const auto file = dir.write("plot.png", png);
  HtmlReport r("t", dir.path());
  r.figure(file, "q");
  r.write(dir.path() / "report.html");
  std::ifstream in(dir.path() / "report.html");
  const std::string page{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  CHECK(page.find("<img src=\"plot.png\" alt=\"q\" loading=\"lazy\" width=\"640\" "
                  "height=\"48\">") != std::string::npos);
  const auto not_png = dir.write("fake.png", "<svg width=\"1\" height=\"1\"/>");
  HtmlReport s("t", dir.path());
  CHECK_THROWS_WITH(s.figure(not_png, "x"), Catch::Contains("no PNG header"));
}

TEST_CASE("figures are images beside the page, by relative path, in one grid per run") {
  const test::TempDir dir;
  std::filesystem::create_directories(dir.path() / "figures");
  const auto svg = dir.write("figures/plot.svg",
                             "<?xml version=\"1.0\"?>\n<svg width=\"560\" height=\"320\" "
                             "xmlns=\"http://www.w3.org/2000/svg\"><rect width=\"1\" "
                             "height=\"1\"/></svg>\n");
  HtmlReport r("t", dir.path());
  r.figure(svg, "alpha");
  r.figure(svg, "q");
  r.paragraph("between");
  r.figure(svg, "theta");
  r.begin_details("all channels");
  r.paragraph("hidden");
  r.end_details();
  r.write(dir.path() / "report.html");
  std::ifstream in(dir.path() / "report.html");
  const std::string page{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  CHECK(page.find("<img src=\"figures/plot.svg\" alt=\"alpha\" loading=\"lazy\" width=\"560\" "
                  "height=\"320\">") != std::string::npos);
  CHECK(page.find("<rect") == std::string::npos);  // not inlined
  const auto grids = [&] {
    std::size_t n = 0;
    for (auto at = page.find("<div class=\"grid\">"); at != std::string::npos;
         at = page.find("<div class=\"grid\">", at + 1))
      ++n;
    return n;
  };
  CHECK(grids() == 2);  // alpha and q share one, theta has its own
  CHECK(page.find("<details><summary>all channels</summary>\n<p>hidden</p>\n</details>") !=
        std::string::npos);
  CHECK_THROWS_AS(r.figure(dir.path() / "missing.svg", "x"), std::runtime_error);
  CHECK_THROWS_AS(r.figure(dir.write("not.svg", "hello"), "x"), std::runtime_error);
}

}  // namespace tailsim::report
