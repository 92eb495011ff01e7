#include "report/html_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <utility>

#include "core/atomic_file.h"

namespace tailsim::report {
namespace {

constexpr const char* kContentsMarker = "<!--contents-->";

// Readable on a laptop screen and in print; heat-map shades that read without colour too
// (the cells hold the numbers) and keep contrast for colour-blind readers (blue/orange).
constexpr const char* kStyle =
    "body{font-family:sans-serif;max-width:1280px;margin:1em auto;padding:0 1em;"
    "line-height:1.35;}"
    "h2{border-bottom:1px solid #bbb;margin-top:2em;}"
    ".wide{overflow-x:auto;max-width:100%;}"
    "table{border-collapse:collapse;margin:0.6em 0;}"
    "td,th{border:1px solid #999;padding:2px 8px;text-align:right;white-space:nowrap;}"
    "th{background:#eee;}td:first-child{text-align:left;}"
    "td.good{background:#cfe3f5;}td.near{background:#fbe3b8;}"
    "td.bad{background:#e69f00;font-weight:bold;}td.muted{color:#888;}"
    ".banner{padding:0.8em 1.2em;border-radius:6px;margin:0.5em 0 1em;}"
    ".banner.pass{background:#d5ecd4;border:2px solid #2b7a2b;}"
    ".banner.fail{background:#f8d7d0;border:2px solid #b3261e;}"
    ".banner strong{font-size:1.4em;display:block;}"
    ".banner p{margin:0.3em 0;}"
    "nav ol{columns:2;margin:0.3em 0;}"
    ".grid{display:grid;grid-template-columns:repeat(auto-fill,minmax(420px,1fr));gap:10px;}"
    "figure{margin:0;}figure img{width:100%;height:auto;display:block;}"
    "figcaption{font-size:0.85em;}"
    "details{margin:0.6em 0;}summary{cursor:pointer;color:#0a4d8c;}";

std::string slug(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (std::isalnum(static_cast<unsigned char>(c)))
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if (!out.empty() && out.back() != '-')
      out += '-';
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out.empty() ? "section" : out;
}

std::string rows_html(const std::vector<std::string>& header,
                      const std::vector<std::vector<Cell>>& rows) {
  std::string t = "<div class=\"wide\"><table>\n<tr>";
  for (const auto& cell : header) t += fmt::format("<th>{}</th>", html_escape(cell));
  t += "</tr>\n";
  for (const auto& row : rows) {
    if (row.size() != header.size()) {
      throw std::invalid_argument(fmt::format("report table: a row has {} cells, the header {}",
                                              row.size(), header.size()));
    }
    t += "<tr>";
    for (const Cell& cell : row)
      t += cell.css_class.empty()
               ? fmt::format("<td>{}</td>", html_escape(cell.text))
               : fmt::format("<td class=\"{}\">{}</td>", html_escape(cell.css_class),
                             html_escape(cell.text));
    t += "</tr>\n";
  }
  return t + "</table></div>\n";
}

}  // namespace

std::string html_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

HtmlReport::HtmlReport(std::string title, std::filesystem::path folder)
    : title_(std::move(title)), folder_(std::move(folder)) {}

void HtmlReport::close_grid() {
  if (in_grid_) body_ += "</div>\n";
  in_grid_ = false;
}

void HtmlReport::heading(const std::string& text, int level) {
  close_grid();
  const int h = level < 1 ? 1 : (level > 6 ? 6 : level);
  std::string id = slug(text);
  for (int n = 2; std::find(ids_.begin(), ids_.end(), id) != ids_.end(); ++n)
    id = fmt::format("{}-{}", slug(text), n);
  ids_.push_back(id);
  if (h == 2) sections_.emplace_back(id, text);
  body_ += fmt::format("<h{0} id=\"{1}\">{2}</h{0}>\n", h, id, html_escape(text));
}

void HtmlReport::paragraph(const std::string& text) {
  close_grid();
  body_ += fmt::format("<p>{}</p>\n", html_escape(text));
}

void HtmlReport::banner(bool passed, const std::string& headline,
                        const std::vector<std::string>& lines) {
  close_grid();
  body_ += fmt::format("<div id=\"verdict\" class=\"banner {}\"><strong>{}</strong>\n",
                       passed ? "pass" : "fail", html_escape(headline));
  for (const auto& l : lines) body_ += fmt::format("<p>{}</p>\n", html_escape(l));
  body_ += "</div>\n";
}

void HtmlReport::contents() {
  close_grid();
  body_ += kContentsMarker;
}

void HtmlReport::table(const std::vector<std::string>& header,
                       const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::vector<Cell>> cells;
  for (const auto& row : rows) {
    std::vector<Cell> r;
    for (const auto& text : row) r.push_back({text});
    cells.push_back(std::move(r));
  }
  cell_table(header, cells);
}

void HtmlReport::cell_table(const std::vector<std::string>& header,
                            const std::vector<std::vector<Cell>>& rows) {
  close_grid();
  body_ += rows_html(header, rows);
}

void HtmlReport::begin_details(const std::string& summary) {
  close_grid();
  body_ += fmt::format("<details><summary>{}</summary>\n", html_escape(summary));
}

void HtmlReport::end_details() {
  close_grid();
  body_ += "</details>\n";
}

namespace {

// The drawing's size (W, H as text) from the file: gnuplot's SVG writes width="W"
// height="H" on its <svg> element; a PNG holds them big-endian at bytes 16..23 (its IHDR).
std::pair<std::string, std::string> drawing_size(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (!in.good() && text.empty()) throw std::runtime_error("report: cannot read " + file.string());
  if (file.extension() == ".png") {
    static constexpr char kSignature[] = "\x89PNG\r\n\x1a\n";
    if (text.size() < 24 || text.compare(0, 8, kSignature, 8) != 0 ||
        text.compare(12, 4, "IHDR") != 0)
      throw std::runtime_error("report: no PNG header in " + file.string());
    const auto be32 = [&](std::size_t at) {
      std::uint32_t v = 0;
      for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(text[at + i]);
      return std::to_string(v);
    };
    return {be32(16), be32(20)};
  }
  const auto start = text.find("<svg");
  if (start == std::string::npos)
    throw std::runtime_error("report: no <svg> element in " + file.string());
  const auto attribute = [&](const char* name) {
    const std::string key = std::string(name) + "=\"";
    const auto at = text.find(key, start);
    if (at == std::string::npos) return std::string();
    const auto end = text.find('"', at + key.size());
    return text.substr(at + key.size(), end - at - key.size());
  };
  return {attribute("width"), attribute("height")};
}

}  // namespace

void HtmlReport::figure(const std::filesystem::path& file, const std::string& caption) {
  const auto [w, h] = drawing_size(file);
  const std::string src =
      (folder_.empty() ? file : file.lexically_proximate(folder_)).generic_string();
  if (!in_grid_) body_ += "<div class=\"grid\">\n";
  in_grid_ = true;
  body_ += fmt::format(
      "<figure><img src=\"{0}\" alt=\"{1}\" loading=\"lazy\"{2}>\n<figcaption>{1} (<a "
      "href=\"{0}\">{3}</a>)"
      "</figcaption></figure>\n",
      html_escape(src), html_escape(caption),
      w.empty() || h.empty()
          ? std::string()
          : fmt::format(" width=\"{}\" height=\"{}\"", html_escape(w), html_escape(h)),
      html_escape(file.filename().string()));
}

std::string HtmlReport::html() const {
  std::string body = body_;
  if (in_grid_) body += "</div>\n";
  const auto marker = body.find(kContentsMarker);
  if (marker != std::string::npos) {
    std::string nav = "<nav><h2 id=\"contents\">Contents</h2><ol>\n";
    for (const auto& [id, text] : sections_)
      nav += fmt::format("<li><a href=\"#{}\">{}</a></li>\n", id, html_escape(text));
    nav += "</ol></nav>\n";
    body.replace(marker, std::string_view(kContentsMarker).size(), nav);
  }
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      "<title>{0}</title>\n<style>{1}</style>\n</head>\n<body>\n<h1>{0}</h1>\n{2}</body>\n"
      "</html>\n",
      html_escape(title_), kStyle, body);
}

void HtmlReport::write(const std::filesystem::path& path) const {
  const std::string page = html();
  write_file_atomically(path, Publish::replace, [&](const std::filesystem::path& temp) {
    std::ofstream out(temp, std::ios::binary);
    out << page;
    if (!out.flush()) throw std::runtime_error("report: cannot write " + path.string());
  });
}

}  // namespace tailsim::report
