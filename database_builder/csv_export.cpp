#include "database_builder/csv_export.h"

#include <fmt/format.h>

#include <cctype>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "core/atomic_directory.h"
#include "core/input_error.h"

namespace tailsim::database_builder {
namespace {

// The axis whose breakpoints `a` annotates one by one (csv_export.h), if any.
std::optional<std::size_t> per_breakpoint_axis(const TableAttribute& a, const TableGrid& grid) {
  const std::size_t underscore = a.name.rfind('_');
  if (underscore == std::string::npos || underscore == 0 || underscore + 1 == a.name.size())
    return std::nullopt;
  const std::string base = a.name.substr(0, underscore), index = a.name.substr(underscore + 1);
  if (base.ends_with("range") || index.size() > 3) return std::nullopt;
  std::size_t i = 0;
  for (const char c : index) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return std::nullopt;
    i = 10 * i + static_cast<std::size_t>(c - '0');
  }
  if (i >= grid.rank() || a.size() != grid.axis(i).breakpoints.size()) return std::nullopt;
  return i;
}

std::string number(double v) { return fmt::format("{}", v); }

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + '"';
}

// One line, whatever the text holds: a comment must not spill into the data.
std::string one_line(const std::string& text) {
  std::string out = text;
  for (char& c : out)
    if (c == '\n' || c == '\r') c = ' ';
  return out;
}

std::string json_of(const TableAttribute& a) {
  const nlohmann::json j = std::visit([](const auto& v) { return nlohmann::json(v); }, a.values);
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string entry(const TableAttribute& a, std::size_t k) {
  if (const auto* s = std::get_if<std::vector<std::string>>(&a.values)) return csv_field((*s)[k]);
  return number(std::get<std::vector<double>>(a.values)[k]);
}

}  // namespace

std::string csv_file_name(const std::string& table_path) {
  std::string name = table_path.starts_with('/') ? table_path.substr(1) : table_path;
  std::string out;
  for (const char c : name) out += c == '/' ? std::string("__") : std::string(1, c);
  return out + ".csv";
}

std::string table_csv(const StoredTable& t, const ExportLabel& label) {
  const GriddedTable& table = t.table;
  const TableGrid& grid = table.grid();
  std::string text =
      fmt::format("# tailsim table {} (docs/publishing.md \"Export to CSV\")\n", t.path);
  text += fmt::format("# source: {} (sha256 {})\n", one_line(label.source), label.sha256);
  text +=
      fmt::format("# unit: {}\n# description: {}\n", table.unit(), one_line(table.description()));
  for (std::size_t i = 0; i < grid.rank(); ++i) {
    const Axis& a = grid.axis(i);
    text += fmt::format("# axis {}: {} [{}], {} breakpoints, out of range: {}\n", i, a.name, a.unit,
                        a.breakpoints.size(), to_string(a.out_of_range));
  }
  std::vector<std::pair<const TableAttribute*, std::size_t>> columns;
  for (const TableAttribute& a : t.attributes) {
    if (const std::optional<std::size_t> axis = per_breakpoint_axis(a, grid)) {
      columns.emplace_back(&a, *axis);
      text += fmt::format("# column {}: one entry per breakpoint of axis {} ({})\n", a.name, *axis,
                          grid.axis(*axis).name);
    } else {
      text += fmt::format("# attribute {}: {}\n", a.name, json_of(a));
    }
  }
  text += "# rows: one per grid point, the last axis varying fastest\n";
  for (std::size_t i = 0; i < grid.rank(); ++i)
    text += csv_field(grid.axis(i).name + "_" + grid.axis(i).unit) + ",";
  text += csv_field(table.name() + "_" + table.unit());
  for (const auto& [a, axis] : columns) {
    text += ',';
    text += csv_field(a->name);
  }
  text += '\n';
  const std::vector<std::size_t> shape = grid.shape();
  std::vector<std::size_t> index(grid.rank());
  for (std::size_t k = 0; k < table.values().size(); ++k) {
    std::size_t rest = k;
    for (std::size_t i = grid.rank(); i-- > 0;) {
      index[i] = rest % shape[i];
      rest /= shape[i];
    }
    for (std::size_t i = 0; i < grid.rank(); ++i)
      text += number(grid.axis(i).breakpoints[index[i]]) + ",";
    text += number(table.values()[k]);
    for (const auto& [a, axis] : columns) {
      text += ',';
      text += entry(*a, index[axis]);
    }
    text += '\n';
  }
  return text;
}

void write_tables_csv(const std::filesystem::path& dir, const std::filesystem::path& database,
                      const ExportLabel& label) {
  write_directory_atomically(dir, [&](const std::filesystem::path& temp) {
    for (const StoredTable& t : read_stored_tables(database)) {
      const std::filesystem::path file = temp / csv_file_name(t.path);
      std::ofstream out(file, std::ios::binary | std::ios::trunc);
      out << table_csv(t, label);
      out.close();
      if (!out) {
        InputLocation where;
        where.file = file.string();
        throw InputError(std::move(where), "cannot write the CSV file",
                         "check the free disk space of the output folder");
      }
    }
  });
}

}  // namespace tailsim::database_builder
