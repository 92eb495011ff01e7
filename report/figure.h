#pragma once
/// A 2-D line/point/error-bar figure rendered to SVG or PNG by gnuplot (Debian package
/// gnuplot-nox; PNG by its cairo terminal, for reports of many dense figures: a browser
/// decodes a PNG in a fraction of the time it lays out an SVG document),
/// the maintained plotting tool the reports use instead of drawing code of our own.
/// The figure's data travel inside the gnuplot script as inline data blocks, so the same
/// figure gives the same SVG byte for byte. Lines longer than the plot is wide in pixels
/// are thinned to the first, minimum, maximum and last point of each pixel column's bucket
/// (what the eye sees of the line is kept, the file is not a copy of the record). Series
/// are told apart by colour (the Okabe-Ito colour-blind-safe palette), by marker and, for
/// lines, by dash pattern; a series' `colour` fixes its place in the palette so one
/// configuration looks the same in every figure. Labels are plain text (gnuplot's
/// enhanced-text markup is off), in the units the caller writes.

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace tailsim::report {

/// truth: a thin dashed line without markers, for a known truth or a reference curve.
enum class SeriesStyle { line, points, error_bars, truth };

struct Series {
  std::string label{};
  std::vector<double> x{};
  std::vector<double> y{};
  std::vector<double> y_error{};  ///< one-sigma half-width; only for error_bars
  SeriesStyle style = SeriesStyle::line;
  int colour = -1;  ///< palette index (colour, marker, dash); -1: the series' position
};

/// The palette's size; `colour` indices wrap around it.
inline constexpr int kPaletteSize = 7;

struct Figure {
  std::string title{};
  std::string x_label{};
  std::string y_label{};
  std::vector<Series> series{};
  int width_px = 560;
  int height_px = 320;
  /// The y range drawn; both NaN (the default) lets gnuplot choose from the data.
  double y_min = std::numeric_limits<double>::quiet_NaN();
  double y_max = std::numeric_limits<double>::quiet_NaN();
};

/// The file format, from the output's extension: ".png" is PNG, anything else SVG.
enum class FigureFormat { svg, png };
FigureFormat figure_format(const std::filesystem::path& file);

/// The gnuplot script that draws `figure` into `file` in `format`. Throws
/// std::invalid_argument for a series whose x, y (and, for error bars, y_error) lengths
/// differ, or a figure with no series or non-positive size.
std::string gnuplot_script(const Figure& figure, const std::filesystem::path& file,
                           FigureFormat format = FigureFormat::svg);

/// Runs gnuplot on the script and leaves the figure at `file` (written atomically), SVG or
/// PNG by its extension (figure_format). Throws std::runtime_error with gnuplot's own
/// message when it is missing or fails; no partial file is left behind.
void render_figure(const Figure& figure, const std::filesystem::path& file);
/// render_figure, for the callers that write SVG.
inline void render_svg(const Figure& figure, const std::filesystem::path& svg) {
  render_figure(figure, svg);
}

}  // namespace tailsim::report
