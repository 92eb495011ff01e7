// The pipeline's report as a reader meets it, in a real browser: the shipped SYNTHETIC
// campaign's report rendered by headless Chromium (Debian's chromium, installed by
// scripts/install-deps.sh) at 1280 x 900. Every figure must load, nothing may reach past
// the window's right edge (wide tables scroll in their own box), and the verdict must be
// in the first screen. Render time is not judged here (a timed test judges the machine;
// docs/pipeline.md has the measurement). Skips with a message where Chromium is absent.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "tests/run_command.h"
#include "tests/temp_dir.h"

namespace fs = std::filesystem;
using tailsim::test::run_program;
using tailsim::test::run_tailsim;
using tailsim::test::slurp;
using tailsim::test::TempDir;

namespace {

const fs::path kSource = TAILSIM_SOURCE_DIR;

std::string shell_quoted(const fs::path& p) {
  return std::string("'").append(p.string()).append("'");
}

std::optional<fs::path> chromium() {
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"}) {
    const auto r = run_program("/bin/sh", std::string("-c 'command -v ") + name + "'");
    if (r.exit_code == 0 && !r.out.empty()) return fs::path(r.out.substr(0, r.out.find('\n')));
  }
  return std::nullopt;
}

std::string unescape(std::string s) {
  for (const auto& [from, to] :
       {std::pair{"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&#39;", "'"}, {"&amp;", "&"}})
    for (auto at = s.find(from); at != std::string::npos; at = s.find(from, at + 1))
      s.replace(at, std::string_view(from).size(), to);
  return s;
}

}  // namespace

TEST_CASE(
    "the pipeline report in headless Chromium: figures load, nothing overflows, the "
    "verdict is on the first screen",
    "[report][browser]") {
  const auto browser = chromium();
  if (!browser) {
    WARN("skipped: no chromium on PATH (scripts/install-deps.sh installs Debian's chromium)");
    return;
  }
  const TempDir dir;
  const auto r =
      run_tailsim("pipeline " + shell_quoted(kSource / "data" / "campaign" / "campaign.toml") +
                  " --out " + shell_quoted(dir.path() / "out") + " --registry " +
                  shell_quoted(dir.path() / "tables") + " --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  // The checking script goes into a copy beside the figures; the report itself has none.
  const fs::path page = dir.path() / "out" / "report_check.html";
  std::string html = slurp(dir.path() / "out" / "report.html");
  CHECK(html.find("<script") == std::string::npos);
  const auto end = html.rfind("</body>");
  REQUIRE(end != std::string::npos);
  html.insert(
      end, "<script>" + slurp(kSource / "tests" / "browser" / "report_check.js") + "</script>\n");
  std::ofstream(page) << html;

  const auto shot = run_program(*browser,
                                "--headless=new --no-sandbox --disable-gpu --hide-scrollbars "
                                "--window-size=1280,900 --virtual-time-budget=60000 --dump-dom " +
                                    shell_quoted("file://" + page.string()));
  INFO(shot.err.substr(0, 2000));
  REQUIRE(shot.exit_code == 0);
  const std::string open = "<pre id=\"browser-check\">";
  const auto at = shot.out.rfind(open);  // the last: the script's own text names it too
  REQUIRE(at != std::string::npos);
  const auto stop = shot.out.find("</pre>", at);
  const auto seen =
      nlohmann::json::parse(unescape(shot.out.substr(at + open.size(), stop - at - open.size())));
  INFO(seen.dump(1));
  WARN("report: " << fs::file_size(dir.path() / "out" / "report.html") << " bytes of HTML, "
                  << seen["images"] << " figures");
  CHECK(seen["images"].get<int>() > 50);  // the validation and estimate figures are there
  CHECK(seen["broken"].empty());
  CHECK(seen["page_scroll_width"].get<int>() <= seen["viewport_width"].get<int>());
  CHECK(seen["overflowing"].empty());
  CHECK(seen["verdict_top"].get<double>() >= 0.0);
  CHECK(seen["verdict_bottom"].get<double>() <= seen["viewport_height"].get<double>());
  CHECK(seen["verdict_text"].get<std::string>().find("PASSED") != std::string::npos);
  CHECK(seen["contents_links"].get<int>() >= 6);
  // The page itself stays small (figures are separate files the page shows).
  CHECK(fs::file_size(dir.path() / "out" / "report.html") < 2'000'000u);
}
