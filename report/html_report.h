#pragma once
/// An HTML report a person reads at a glance: a verdict banner, a table of contents made
/// from the section headings, tables (cells may carry a class, e.g. a heat-map shade),
/// collapsible detail blocks and figures laid out in a grid. Figures are SVG or PNG files
/// shown with <img loading="lazy">, by a path relative to the report's folder: a browser
/// draws an image far faster than hundreds of inline SVG trees, and the page stays small. The
/// report's folder (the HTML and its figures/) is what stands alone: no scripts, no external
/// references. All text is escaped.

#include <filesystem>
#include <string>
#include <vector>

namespace tailsim::report {

/// A table cell with an optional CSS class of the report's style sheet: "good", "near",
/// "bad" (heat-map shades against a limit), "muted" (not judged).
struct Cell {
  std::string text;
  std::string css_class{};
};

class HtmlReport {
 public:
  /// `folder` is where the HTML will be written: figure paths are made relative to it.
  explicit HtmlReport(std::string title, std::filesystem::path folder = {});

  /// Level 2 headings are the sections: they get an id and an entry in the contents.
  void heading(const std::string& text, int level = 2);
  void paragraph(const std::string& text);
  /// The verdict, first on the page: green when `passed`, red otherwise; `lines` below it.
  void banner(bool passed, const std::string& headline, const std::vector<std::string>& lines);
  /// Where the table of contents of every level-2 heading (before or after it) goes.
  void contents();
  /// Every row must have as many cells as `header` (std::invalid_argument otherwise).
  void table(const std::vector<std::string>& header,
             const std::vector<std::vector<std::string>>& rows);
  /// The same with a class per cell (heat maps, muted rows).
  void cell_table(const std::vector<std::string>& header,
                  const std::vector<std::vector<Cell>>& rows);
  /// A block closed by default, opened by a click on `summary` (HTML <details>).
  void begin_details(const std::string& summary);
  void end_details();
  /// Shows the SVG or PNG file (std::runtime_error naming it when it cannot be read or holds
  /// no <svg> element, or no PNG header for a .png). Its drawing size goes in the <img> so
  /// the layout is known before it loads. Consecutive figures share one grid.
  void figure(const std::filesystem::path& file, const std::string& caption);

  std::string html() const;
  /// Writes html() atomically (core/atomic_file.h), replacing an older report.
  void write(const std::filesystem::path& path) const;

 private:
  void close_grid();

  std::string title_;
  std::filesystem::path folder_;
  std::string body_;
  std::vector<std::pair<std::string, std::string>> sections_;  ///< id, text
  std::vector<std::string> ids_;
  bool in_grid_ = false;
};

/// Text with &, <, >, " and ' escaped for HTML.
std::string html_escape(const std::string& text);

}  // namespace tailsim::report
