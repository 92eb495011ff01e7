#include "report/figure.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "core/atomic_file.h"

extern char** environ;

namespace tailsim::report {
namespace {

// A gnuplot double-quoted string: backslash and quote escaped.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out += '"';
}

void check(const Figure& figure) {
  if (figure.series.empty())
    throw std::invalid_argument("figure '" + figure.title + "' has no series");
  if (figure.width_px <= 0 || figure.height_px <= 0) {
    throw std::invalid_argument("figure '" + figure.title + "' has a non-positive size");
  }
  for (const Series& s : figure.series) {
    const bool bars = s.style == SeriesStyle::error_bars;
    if (s.x.size() != s.y.size() || (bars && s.y_error.size() != s.y.size())) {
      throw std::invalid_argument(fmt::format("figure '{}', series '{}': x, y{} lengths differ",
                                              figure.title, s.label, bars ? " and y_error" : ""));
    }
  }
}

// Okabe & Ito (2008) colours without yellow (too pale on white), each with its own marker
// (gnuplot point types: filled circle, square, triangle, diamond, open circle, ...) and dash.
constexpr const char* kColours[kPaletteSize] = {"#000000", "#e69f00", "#0072b2", "#009e73",
                                                "#d55e00", "#56b4e9", "#cc79a7"};
constexpr int kMarkers[kPaletteSize] = {7, 5, 9, 13, 6, 4, 11};
constexpr int kDashes[kPaletteSize] = {1, 2, 4, 5, 3, 1, 2};

std::string plot_style(const Series& s, std::size_t position, std::size_t points) {
  const int i = (s.colour >= 0 ? s.colour : static_cast<int>(position)) % kPaletteSize;
  const std::string look = fmt::format("lc rgb '{}' pt {} ps 0.7", kColours[i], kMarkers[i]);
  switch (s.style) {
    case SeriesStyle::line:
      // About eight markers along the line, so it can be told apart in grey print too.
      return fmt::format("with linespoints lw 1.5 dt {} {} pi {}", kDashes[i], look,
                         std::max<std::size_t>(1, points / 8));
    case SeriesStyle::points: return "with points " + look;
    case SeriesStyle::truth: return fmt::format("with lines lw 1.2 dt 3 lc rgb '{}'", kColours[i]);
    case SeriesStyle::error_bars: return "with yerrorbars " + look;
  }
  return "";
}

// The points of a line that survive thinning to `buckets` columns (all of them when the
// line is short): per bucket of consecutive samples its minimum and maximum, in their
// order, and the line's first and last sample. NaN samples (gaps) are kept.
std::vector<std::size_t> thinned(const Series& s, std::size_t buckets) {
  const std::size_t n = s.x.size();
  std::vector<std::size_t> keep;
  if (s.style != SeriesStyle::line || n <= 2 * buckets) {
    for (std::size_t k = 0; k < n; ++k) keep.push_back(k);
    return keep;
  }
  keep.push_back(0);
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t lo = b * n / buckets, hi = (b + 1) * n / buckets;
    std::size_t lowest = lo, highest = lo;
    for (std::size_t k = lo; k < hi; ++k) {
      if (std::isnan(s.y[k])) keep.push_back(k);
      if (s.y[k] < s.y[lowest]) lowest = k;
      if (s.y[k] > s.y[highest]) highest = k;
    }
    keep.push_back(std::min(lowest, highest));
    keep.push_back(std::max(lowest, highest));
  }
  keep.push_back(n - 1);
  std::sort(keep.begin(), keep.end());
  keep.erase(std::unique(keep.begin(), keep.end()), keep.end());
  return keep;
}

std::string read_all(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Runs `gnuplot script` with stderr into `log`; returns the exit status (-1: not started).
int run_gnuplot(const std::filesystem::path& script, const std::filesystem::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  std::string program = "gnuplot", argument = script.string();
  char* argv[] = {program.data(), argument.data(), nullptr};
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

}  // namespace

FigureFormat figure_format(const std::filesystem::path& file) {
  return file.extension() == ".png" ? FigureFormat::png : FigureFormat::svg;
}

std::string gnuplot_script(const Figure& figure, const std::filesystem::path& file,
                           FigureFormat format) {
  check(figure);
  std::ostringstream s;
  // Buckets of about 3 pixels of the plot area (the figure less its margins).
  const auto buckets = static_cast<std::size_t>(std::max(figure.width_px / 4, 50));
  std::vector<std::size_t> drawn;
  for (std::size_t i = 0; i < figure.series.size(); ++i) {
    const Series& series = figure.series[i];
    const std::vector<std::size_t> keep = thinned(series, buckets);
    drawn.push_back(keep.size());
    s << "$d" << i << " << EOD\n";
    // 9 significant digits: far below a pixel, and the same figure gives the same script.
    for (const std::size_t k : keep) {
      s << fmt::format("{:.9g} {:.9g}", series.x[k], series.y[k]);
      if (series.style == SeriesStyle::error_bars) s << fmt::format(" {:.9g}", series.y_error[k]);
      s << '\n';
    }
    s << "EOD\n";
  }
  // The cairo PNG terminal's points are the SVG's pixels at 96/72: 'sans,8' there is the
  // SVG's 'sans,11' drawn the same size.
  if (format == FigureFormat::png)
    s << fmt::format(
        "set terminal pngcairo size {},{} noenhanced font 'sans,8' background '#ffffff'\n",
        figure.width_px, figure.height_px);
  else
    s << fmt::format("set terminal svg size {},{} noenhanced font 'sans,11' background '#ffffff'\n",
                     figure.width_px, figure.height_px);
  s << "set output " << quoted(file.string()) << '\n'
    << "set title " << quoted(figure.title) << '\n'
    << "set xlabel " << quoted(figure.x_label) << '\n'
    << "set ylabel " << quoted(figure.y_label) << '\n'
    << "set grid\nset key below left Left reverse maxrows 3\nset datafile missing 'nan'\n";
  if (std::isfinite(figure.y_min) && std::isfinite(figure.y_max) && figure.y_min < figure.y_max)
    s << fmt::format("set yrange [{:.9g}:{:.9g}]\n", figure.y_min, figure.y_max);
  s << "plot ";
  for (std::size_t i = 0; i < figure.series.size(); ++i) {
    const Series& series = figure.series[i];
    s << (i ? ", " : "") << "$d" << i << " using 1:2"
      << (series.style == SeriesStyle::error_bars ? ":3" : "") << ' '
      << plot_style(series, i, drawn[i]) << " title " << quoted(series.label);
  }
  s << "\nunset output\n";
  return s.str();
}

void render_figure(const Figure& figure, const std::filesystem::path& file) {
  write_file_atomically(file, Publish::replace, [&](const std::filesystem::path& temp) {
    const std::filesystem::path script = temp.string() + ".gp", log = temp.string() + ".log";
    struct Cleanup {
      std::filesystem::path a, b;
      ~Cleanup() {
        std::error_code ignored;
        std::filesystem::remove(a, ignored);
        std::filesystem::remove(b, ignored);
      }
    } cleanup{script, log};
    std::ofstream(script) << gnuplot_script(figure, temp, figure_format(file));
    const int status = run_gnuplot(script, log);
    if (status != 0) {
      const std::string message = read_all(log);
      throw std::runtime_error(
          status < 0 ? "could not run gnuplot (install the Debian package gnuplot-nox)"
                     : fmt::format("gnuplot failed on figure '{}': {}", figure.title, message));
    }
  });
}

}  // namespace tailsim::report
