#include "report/figure.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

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

const char* plot_style(SeriesStyle style) {
  switch (style) {
    case SeriesStyle::line: return "with lines lw 1.5";
    case SeriesStyle::points: return "with points pt 7 ps 0.6";
    case SeriesStyle::error_bars: return "with yerrorbars pt 7 ps 0.6";
  }
  return "";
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

std::string gnuplot_script(const Figure& figure, const std::filesystem::path& svg) {
  check(figure);
  std::ostringstream s;
  for (std::size_t i = 0; i < figure.series.size(); ++i) {
    const Series& series = figure.series[i];
    s << "$d" << i << " << EOD\n";
    for (std::size_t k = 0; k < series.x.size(); ++k) {
      s << fmt::format("{:.17g} {:.17g}", series.x[k], series.y[k]);
      if (series.style == SeriesStyle::error_bars) s << fmt::format(" {:.17g}", series.y_error[k]);
      s << '\n';
    }
    s << "EOD\n";
  }
  s << fmt::format("set terminal svg size {},{} noenhanced font 'sans,11' background '#ffffff'\n",
                   figure.width_px, figure.height_px)
    << "set output " << quoted(svg.string()) << '\n'
    << "set title " << quoted(figure.title) << '\n'
    << "set xlabel " << quoted(figure.x_label) << '\n'
    << "set ylabel " << quoted(figure.y_label) << '\n'
    << "set grid\nset key outside right top\nset datafile missing 'nan'\nplot ";
  for (std::size_t i = 0; i < figure.series.size(); ++i) {
    const Series& series = figure.series[i];
    s << (i ? ", " : "") << "$d" << i << " using 1:2"
      << (series.style == SeriesStyle::error_bars ? ":3" : "") << ' ' << plot_style(series.style)
      << " title " << quoted(series.label);
  }
  s << "\nunset output\n";
  return s.str();
}

void render_svg(const Figure& figure, const std::filesystem::path& svg) {
  write_file_atomically(svg, Publish::replace, [&](const std::filesystem::path& temp) {
    const std::filesystem::path script = temp.string() + ".gp", log = temp.string() + ".log";
    struct Cleanup {
      std::filesystem::path a, b;
      ~Cleanup() {
        std::error_code ignored;
        std::filesystem::remove(a, ignored);
        std::filesystem::remove(b, ignored);
      }
    } cleanup{script, log};
    std::ofstream(script) << gnuplot_script(figure, temp);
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
