#include "windtunnel_data/section_csv.h"

#include <fmt/format.h>

#include <array>
#include <charconv>
#include <fstream>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/atomic_file.h"
#include "core/byte_order_mark.h"
#include "core/input_error.h"
#include "core/quoted_text.h"
#include "core/units.h"
#include "windtunnel_data/section_checks.h"

namespace tailsim::windtunnel_data {
namespace {

constexpr std::string_view kSchemaName = "tailsim-section-data";
constexpr std::string_view kSchemaVersion = "1.0";

enum Column {
  kRun,
  kFacility,
  kSection,
  kIce,
  kSpeed,
  kReynolds,
  kElevator,
  kAlpha,
  kCl,
  kCd,
  kCm,
  kCh,
  kColumns
};

struct ColumnSpec {
  std::string_view name;
  std::optional<units::Dimension> dimension;  // nullopt: a text column, no unit
};

constexpr std::array<ColumnSpec, kColumns> kSpecs{{{"run", std::nullopt},
                                                   {"facility", std::nullopt},
                                                   {"section", std::nullopt},
                                                   {"ice", std::nullopt},
                                                   {"speed", units::dim::kSpeed},
                                                   {"reynolds", units::dim::kNone},
                                                   {"elevator", units::dim::kAngle},
                                                   {"alpha", units::dim::kAngle},
                                                   {"Cl", units::dim::kNone},
                                                   {"Cd", units::dim::kNone},
                                                   {"Cm", units::dim::kNone},
                                                   {"Ch", units::dim::kNone}}};

constexpr std::string_view kHeader =
    "run,facility,section,ice,speed_kt,reynolds_1,elevator_deg,alpha_deg,Cl_1,Cd_1,Cm_1,Ch_1";

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> cells;
  for (std::size_t start = 0;;) {
    const auto comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) return cells;
    start = comma + 1;
  }
}

// Locale-independent (std::from_chars); one leading '+' allowed.
std::optional<double> parse_number(std::string_view s) {
  if (s.size() > 1 && s[0] == '+' && s[1] != '-') s.remove_prefix(1);
  double x = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return x;
}

InputLocation at(const std::string& file, std::optional<std::size_t> line,
                 std::optional<std::size_t> column = std::nullopt, std::string channel = {}) {
  InputLocation where;
  where.file = file;
  where.line = line;
  where.column = column;
  where.channel = std::move(channel);
  return where;
}

class Reader {
 public:
  explicit Reader(const std::filesystem::path& path) : file_(path.string()) {}

  SectionDataSet read() {
    std::ifstream in(file_, std::ios::binary);
    if (!in) throw InputError(at(file_, {}), "cannot open the file", "check the path");
    std::string line;
    bool have_header = false;
    while (std::getline(in, line)) {
      ++line_no_;
      std::string_view raw = line;
      if (line_no_ == 1) {
        if (const std::string_view encoding = wide_encoding_by_bom(raw); !encoding.empty()) {
          fail({},
               fmt::format("the file is {} text (it starts with a {} byte-order mark)", encoding,
                           encoding),
               "save it as UTF-8 or plain ASCII text");
        }
        raw = without_utf8_bom(raw);  // "UTF-8 with BOM" is UTF-8
      }
      const std::string_view text = trim(raw);
      if (text.empty()) continue;
      if (text.front() == '#') {
        if (have_header) {
          fail({}, "a '#' line after the header",
               "move metadata and comments before the header line");
        }
        metadata(text.substr(1));
      } else if (!have_header) {
        header(text);
        have_header = true;
      } else {
        row(text);
      }
    }
    if (!schema_seen_) {
      throw InputError(
          at(file_, {}), "no '# schema:' line",
          fmt::format("start the file with '# schema: {} {}'", kSchemaName, kSchemaVersion));
    }
    if (data_.runs.empty()) {
      throw InputError(at(file_, line_no_), "no data rows", "add the runs' alpha points");
    }
    for (SectionRun& r : data_.runs) r.provenance = provenance_;
    check_section_data(data_, [this](std::size_t run, std::optional<std::size_t> point) {
      return at(file_, lines_[run][point.value_or(0)]);
    });
    return std::move(data_);
  }

 private:
  [[noreturn]] void fail(std::optional<std::size_t> column, const std::string& problem,
                         const std::string& fix, std::string channel = {}) const {
    throw InputError(at(file_, line_no_, column, std::move(channel)), problem, fix);
  }

  void metadata(std::string_view text) {
    const auto colon = text.find(':');
    if (colon == std::string_view::npos) return;  // a comment
    const std::string key(trim(text.substr(0, colon)));
    const std::string value(trim(text.substr(colon + 1)));
    if (!seen_keys_.insert(key).second) {
      fail({}, fmt::format("metadata key {} given twice", quoted_text(key)), "keep one");
    }
    if (key == "schema") {
      schema(value);
    } else if (key == "title") {
      data_.title = value;
    } else if (key == "source") {
      provenance_.source = value;
    } else if (key == "date") {
      provenance_.date = value;
    } else if (key == "generator") {
      provenance_.generator = value;
    } else if (key == "synthetic") {
      if (value != "true" && value != "false") {
        fail({}, fmt::format("synthetic: {} is not true or false", quoted_text(value)),
             "write 'true' or 'false'");
      }
      provenance_.synthetic = value == "true";
    } else if (key == "seed") {
      std::uint64_t seed = 0;
      const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), seed);
      if (value.empty() || ec != std::errc() || end != value.data() + value.size()) {
        fail({}, fmt::format("seed {} is not a non-negative integer", quoted_text(value)),
             "write the generator's integer seed");
      }
      provenance_.seed = seed;
    } else {
      fail({}, fmt::format("unknown metadata key {}", quoted_text(key)),
           "use schema, title, source, date, synthetic, generator or seed (or a '#' comment "
           "without ':')");
    }
  }

  void schema(const std::string& value) {
    const auto space = value.find(' ');
    const std::string name = value.substr(0, space);
    const std::string version = space == std::string::npos ? "" : value.substr(space + 1);
    if (name != kSchemaName || version.empty()) {
      fail({}, fmt::format("schema {} is not '{} <version>'", quoted_text(value), kSchemaName),
           fmt::format("write '# schema: {} {}'", kSchemaName, kSchemaVersion));
    }
    if (version.substr(0, version.find('.')) != "1") {
      fail({},
           fmt::format("schema version {} is not supported (this tailsim reads 1.x)",
                       printable_text(version)),
           "convert the file with the tailsim that wrote it, or upgrade tailsim");
    }
    schema_seen_ = true;
  }

  void header(std::string_view text) {
    if (!schema_seen_) {
      fail({}, "the header comes before the '# schema:' line",
           fmt::format("start the file with '# schema: {} {}'", kSchemaName, kSchemaVersion));
    }
    const auto cells = split(text);
    index_.fill(kColumns);
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const std::string cell(cells[c]);
      const auto under = cell.rfind('_');
      const std::string name = under == std::string::npos ? cell : cell.substr(0, under);
      std::size_t k = 0;
      while (k < kColumns && !(kSpecs[k].name == (kSpecs[k].dimension ? name : cell))) ++k;
      if (k == kColumns) {
        fail(c + 1, fmt::format("unknown column {}", quoted_text(cell)),
             fmt::format("use the columns {}", kHeader), printable_text(cell));
      }
      // The column's name is a known one; the unit after it may still be any bytes.
      if (index_[k] != kColumns) {
        fail(c + 1, fmt::format("column {} twice", quoted_text(cell)), "keep one");
      }
      index_[k] = c;
      if (const auto& dimension = kSpecs[k].dimension) {
        if (under == std::string::npos) {
          fail(c + 1, fmt::format("column {} has no unit", quoted_text(cell)),
               fmt::format("name it {}_<unit>", name), name);
        }
        const std::string unit_text = cell.substr(under + 1);
        try {
          units_[k] = units::parse(unit_text);
        } catch (const units::UnknownUnit& e) {
          // The reason may quote a character of the unit: escaped, not cut.
          fail(c + 1,
               fmt::format("unknown unit {} of column {}: {}", quoted_text(unit_text),
                           quoted_text(cell), printable_text(e.reason(), std::string::npos)),
               "use a unit of docs/units.md", name);
        }
        if (!(units_[k].dimension == *dimension)) {
          fail(c + 1,
               fmt::format("column {} is in {} ({}), expected a unit of {}", quoted_text(cell),
                           printable_text(unit_text), units_[k].dimension.to_string(),
                           units::si_text(*dimension)),
               "write the column in a unit of the right kind", name);
        }
      }
    }
    for (std::size_t k = 0; k < kColumns; ++k) {
      if (index_[k] == kColumns) {
        fail({}, fmt::format("column '{}' is missing", kSpecs[k].name),
             fmt::format("use the columns {}", kHeader), std::string(kSpecs[k].name));
      }
    }
    width_ = cells.size();
  }

  void row(std::string_view text) {
    const auto cells = split(text);
    if (cells.size() != width_) {
      fail({}, fmt::format("row has {} cells, the header {}", cells.size(), width_),
           "give every row one cell per header column");
    }
    std::array<double, kColumns> x{};
    for (std::size_t k = kSpeed; k < kColumns; ++k) {
      const auto value = parse_number(cells[index_[k]]);
      if (!value) {
        fail(index_[k] + 1, fmt::format("{} is not a number", quoted_text(cells[index_[k]])),
             "write a decimal number ('.' as decimal point)", std::string(kSpecs[k].name));
      }
      x[k] = units_[k].to_si(*value);
    }
    const std::string id(cells[index_[kRun]]);
    if (data_.runs.empty() || data_.runs.back().id != id) {
      for (const SectionRun& r : data_.runs) {
        if (r.id == id) {
          fail(index_[kRun] + 1, fmt::format("rows of run {} are not consecutive", quoted_text(id)),
               "keep each run's rows together (or give the runs different ids)", "run");
        }
      }
      SectionRun r;
      r.id = id;
      r.facility = cells[index_[kFacility]];
      r.section = cells[index_[kSection]];
      r.ice = cells[index_[kIce]];
      r.speed = x[kSpeed];
      r.reynolds = x[kReynolds];
      r.elevator = x[kElevator];
      data_.runs.push_back(std::move(r));
      lines_.emplace_back();
    }
    SectionRun& r = data_.runs.back();
    const std::array<std::pair<Column, bool>, 6> constant{
        {{kFacility, cells[index_[kFacility]] == r.facility},
         {kSection, cells[index_[kSection]] == r.section},
         {kIce, cells[index_[kIce]] == r.ice},
         {kSpeed, x[kSpeed] == r.speed},
         {kReynolds, x[kReynolds] == r.reynolds},
         {kElevator, x[kElevator] == r.elevator}}};
    for (const auto& [k, same] : constant) {
      if (!same) {
        fail(index_[k] + 1,
             fmt::format("{} changes within run {}", kSpecs[k].name, quoted_text(id)),
             "one run has one condition: start a new run id for the new value",
             std::string(kSpecs[k].name));
      }
    }
    r.alpha.push_back(x[kAlpha]);
    r.cl.push_back(x[kCl]);
    r.cd.push_back(x[kCd]);
    r.cm.push_back(x[kCm]);
    r.ch.push_back(x[kCh]);
    lines_.back().push_back(line_no_);
  }

  std::string file_;
  std::size_t line_no_ = 0;
  bool schema_seen_ = false;
  std::set<std::string> seen_keys_;
  std::array<std::size_t, kColumns> index_{};
  std::array<units::Unit, kColumns> units_{};
  std::size_t width_ = 0;
  Provenance provenance_;
  SectionDataSet data_;
  std::vector<std::vector<std::size_t>> lines_;  // per run, the line of each point
};

// Cells cannot hold the separator; no text can hold a line break.
void check_text(std::string_view text, std::string_view forbidden) {
  if (text.find_first_of(forbidden) != std::string_view::npos) {
    throw std::invalid_argument(fmt::format(
        "section CSV: {} holds a line break, or a ',' in a cell (write HDF5)", quoted_text(text)));
  }
}

}  // namespace

SectionDataSet read_section_csv(const std::filesystem::path& path) { return Reader(path).read(); }

void write_section_csv(const std::filesystem::path& path, const SectionDataSet& data) {
  const Provenance provenance = data.runs.empty() ? Provenance{} : data.runs.front().provenance;
  std::string out = fmt::format("# schema: {} {}\n", kSchemaName, kSchemaVersion);
  for (const SectionRun& r : data.runs) {
    if (!(r.provenance == provenance)) {
      throw std::invalid_argument("section CSV: runs of different provenance (write HDF5)");
    }
    for (const std::string_view text : {std::string_view(r.id), std::string_view(r.facility),
                                        std::string_view(r.section), std::string_view(r.ice)}) {
      check_text(text, ",\r\n");
    }
  }
  for (const auto& [key, value] :
       {std::pair<std::string_view, std::string_view>{"title", data.title},
        {"source", provenance.source},
        {"date", provenance.date},
        {"generator", provenance.generator}}) {
    check_text(value, "\r\n");
    if (!value.empty()) out += fmt::format("# {}: {}\n", key, value);
  }
  out += fmt::format("# synthetic: {}\n", provenance.synthetic);
  if (provenance.seed) out += fmt::format("# seed: {}\n", *provenance.seed);
  check_section_data(data, [&](std::size_t run, std::optional<std::size_t>) {
    return at(path.string(), {}, {}, data.runs[run].id);
  });
  out += kHeader;
  out += '\n';
  for (const SectionRun& r : data.runs) {
    for (std::size_t k = 0; k < r.alpha.size(); ++k) {
      out += fmt::format("{},{},{},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n",
                         r.id, r.facility, r.section, r.ice, r.speed / units::kKnot, r.reynolds,
                         units::rad_to_deg(r.elevator), units::rad_to_deg(r.alpha[k]), r.cl[k],
                         r.cd[k], r.cm[k], r.ch[k]);
    }
  }
  write_file_atomically(path, Publish::replace, [&](const std::filesystem::path& temp) {
    std::ofstream file(temp, std::ios::binary);
    file << out;
    file.close();
    if (!file) {
      throw InputError(at(temp.string(), {}), "cannot write the file", "check disk space");
    }
  });
}

}  // namespace tailsim::windtunnel_data
