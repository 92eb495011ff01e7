#include "report/html_report.h"

#include <fmt/format.h>

#include <fstream>
#include <iterator>
#include <stdexcept>

#include "core/atomic_file.h"

namespace tailsim::report {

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

HtmlReport::HtmlReport(std::string title) : title_(std::move(title)) {}

void HtmlReport::heading(const std::string& text, int level) {
  const int h = level < 1 ? 1 : (level > 6 ? 6 : level);
  body_ += fmt::format("<h{0}>{1}</h{0}>\n", h, html_escape(text));
}

void HtmlReport::paragraph(const std::string& text) {
  body_ += fmt::format("<p>{}</p>\n", html_escape(text));
}

void HtmlReport::table(const std::vector<std::string>& header,
                       const std::vector<std::vector<std::string>>& rows) {
  std::string t = "<table>\n<tr>";
  for (const auto& cell : header) t += fmt::format("<th>{}</th>", html_escape(cell));
  t += "</tr>\n";
  for (const auto& row : rows) {
    if (row.size() != header.size()) {
      throw std::invalid_argument(fmt::format("report table: a row has {} cells, the header {}",
                                              row.size(), header.size()));
    }
    t += "<tr>";
    for (const auto& cell : row) t += fmt::format("<td>{}</td>", html_escape(cell));
    t += "</tr>\n";
  }
  body_ += t + "</table>\n";
}

void HtmlReport::figure(const std::filesystem::path& svg, const std::string& caption) {
  std::ifstream in(svg, std::ios::binary);
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const auto start = text.find("<svg");
  if (!in.good() && text.empty()) throw std::runtime_error("report: cannot read " + svg.string());
  if (start == std::string::npos)
    throw std::runtime_error("report: no <svg> element in " + svg.string());
  body_ +=
      fmt::format("<figure>\n{}\n<figcaption>{} (<a href=\"{}\">{}</a>)</figcaption>\n</figure>\n",
                  text.substr(start), html_escape(caption), html_escape(svg.filename().string()),
                  html_escape(svg.filename().string()));
}

std::string HtmlReport::html() const {
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{0}</title>\n"
      "<style>body{{font-family:sans-serif;max-width:1100px;margin:2em auto;}}"
      "table{{border-collapse:collapse;margin:1em 0;}}td,th{{border:1px solid #999;"
      "padding:2px 8px;text-align:right;}}th{{background:#eee;}}figure{{margin:1em 0;}}</style>\n"
      "</head>\n<body>\n<h1>{0}</h1>\n{1}</body>\n</html>\n",
      html_escape(title_), body_);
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
