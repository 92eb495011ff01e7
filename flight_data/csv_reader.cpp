#include "flight_data/csv_reader.h"

#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/byte_order_mark.h"
#include "core/input_error.h"
#include "core/quoted_text.h"
#include "flight_data/channel_vocabulary.h"
#include "flight_data/location.h"
#include "flight_data/maneuver_metadata.h"
#include "flight_data/number_text.h"

namespace tailsim::flight_data {
namespace {

struct Line {
  std::size_t number;  // 1-based
  std::string_view text;
};

std::vector<std::string_view> split_cells(std::string_view row) {
  std::vector<std::string_view> cells;
  for (std::size_t start = 0;;) {
    const std::size_t comma = row.find(',', start);
    cells.push_back(trim(row.substr(start, comma - start)));
    if (comma == std::string_view::npos) return cells;
    start = comma + 1;
  }
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (!in.good() && !in.eof()) {
    throw InputError(in_file(path.string()), "cannot read the file",
                     "check the path and that it is a readable file");
  }
  return text;
}

std::vector<Channel> parse_header(const Line& header, const std::string& file) {
  std::vector<Channel> channels;
  const std::vector<std::string_view> cells = split_cells(header.text);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    InputLocation where = at_cell(file, header.number, i + 1);
    const std::string_view cell = cells[i];
    // Channel names appear in every later message: plain text only.
    if (!is_printable_text(cell)) {
      throw InputError(where,
                       "header cell " + quoted_text(cell) +
                           " holds control characters or bytes that are not UTF-8 text",
                       "name the columns in plain text, e.g. alpha_deg; if this is not a CSV "
                       "file, give the right file");
    }
    const std::size_t cut = cell.rfind('_');
    if (cut == std::string_view::npos || cut == 0 || cut + 1 == cell.size()) {
      throw InputError(
          where,
          "header cell " + quoted_text(cell) + " has no unit; columns are named <channel>_<unit>",
          "rename the column, e.g. alpha_deg or V_ft/s, or CX_1 for a "
          "dimensionless value");
    }
    std::string name(cell.substr(0, cut));
    where.channel = name;
    for (std::size_t j = 0; j < i; ++j) {
      if (channels[j].name == name) {
        throw InputError(
            where,
            "channel " + quoted_text(name) + " already names column " + std::to_string(j + 1),
            "keep one column per channel, or rename one of them");
      }
    }
    units::Unit unit = channel_unit(name, cell.substr(cut + 1), where);
    channels.push_back({std::move(name), std::move(unit), {}});
  }
  return channels;
}

}  // namespace

Maneuver read_csv(const std::filesystem::path& path, const CheckOptions& options) {
  const std::string file = path.string();
  if (!std::filesystem::is_regular_file(path)) {
    throw InputError(in_file(file), "no such file", "check the path");
  }
  const std::string content = read_text(path);
  if (const std::string_view encoding = wide_encoding_by_bom(content); !encoding.empty()) {
    throw InputError(in_file(file),
                     "the file is " + std::string(encoding) + " text (it starts with a " +
                         std::string(encoding) + " byte-order mark)",
                     "save it as UTF-8 or plain ASCII text");
  }
  const std::string_view text = without_utf8_bom(content);  // "UTF-8 with BOM" is UTF-8

  std::vector<MetadataEntry> entries;
  std::optional<Line> header;
  std::vector<Line> rows;
  std::size_t number = 0;
  for (std::size_t pos = 0; pos < text.size();) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + pos, end - pos);
    pos = end + 1;
    ++number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    line = trim(line);
    if (line.empty()) continue;
    if (header) {
      rows.push_back({number, line});
    } else if (line.front() == '#') {
      const std::string_view body = line.substr(1);
      const std::size_t colon = body.find(':');
      if (colon != std::string_view::npos) {
        entries.push_back({std::string(trim(body.substr(0, colon))),
                           std::string(trim(body.substr(colon + 1))), at_line(file, number)});
      }
    } else {
      header = Line{number, line};
    }
  }
  if (!header) {
    throw InputError(in_file(file),
                     text.empty() ? "the file is empty" : "the file has no header line",
                     "start the file with a header naming the columns, e.g. "
                     "t_s,V_ft/s,alpha_deg, then one row per sample");
  }
  if (rows.empty()) {
    throw InputError(at_line(file, header->number), "the file has a header but no data rows",
                     "add the samples below the header, one row per time step");
  }

  std::vector<Channel> channels = parse_header(*header, file);
  for (Channel& c : channels) c.si.reserve(rows.size());
  SampleOrigin origin{file, {}};
  origin.lines.reserve(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Line& row = rows[k];
    const std::vector<std::string_view> cells = split_cells(row.text);
    if (cells.size() != channels.size()) {
      const std::string counts = std::to_string(cells.size()) + " cells but the header has " +
                                 std::to_string(channels.size());
      if (k + 1 == rows.size() && cells.size() < channels.size()) {
        throw InputError(at_line(file, row.number),
                         "the last row has " + counts + ": the file looks truncated",
                         "copy or export the file again, or delete the incomplete last row");
      }
      throw InputError(at_line(file, row.number), "the row has " + counts,
                       "give every row one cell per header column");
    }
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const std::optional<double> value = parse_number(cells[i]);
      if (!value) {
        throw InputError(at_cell(file, row.number, i + 1, channels[i].name),
                         cells[i].empty() ? std::string("the cell is empty")
                                          : quoted_text(cells[i]) + " is not a number",
                         "write a decimal number such as -0.25 or 1.5e-3, with '.' as the "
                         "decimal point");
      }
      channels[i].si.push_back(channels[i].unit.to_si(*value));
    }
    origin.lines.push_back(row.number);
  }

  Metadata metadata = make_metadata(path, entries, channels);
  Maneuver maneuver(std::move(metadata), std::move(channels));
  check_maneuver(maneuver, options, origin);
  return maneuver;
}

}  // namespace tailsim::flight_data
