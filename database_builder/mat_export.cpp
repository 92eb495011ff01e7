#include "database_builder/mat_export.h"

#include <matio.h>

#include <cctype>
#include <cstdint>
#include <memory>
#include <set>
#include <vector>

#include "core/atomic_file.h"
#include "core/input_error.h"
#include "database_builder/database_tables.h"

namespace tailsim::database_builder {
namespace {

namespace fs = std::filesystem;

struct MatCloser {
  void operator()(mat_t* m) const { Mat_Close(m); }
};
struct VarFreer {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using Var = std::unique_ptr<matvar_t, VarFreer>;

InputError write_error(const fs::path& file, const std::string& what) {
  InputLocation where;
  where.file = file.string();
  return InputError(std::move(where), "matio could not " + what,
                    "check the free disk space of the output folder");
}

// UTF-8 to the UTF-16 code units MATLAB keeps text in; a malformed byte becomes U+FFFD.
std::vector<std::uint16_t> utf16(const std::string& text) {
  std::vector<std::uint16_t> out;
  for (std::size_t i = 0; i < text.size();) {
    const auto byte = static_cast<unsigned char>(text[i]);
    const std::size_t length = byte < 0x80           ? 1
                               : (byte >> 5) == 0x6  ? 2
                               : (byte >> 4) == 0xE  ? 3
                               : (byte >> 3) == 0x1E ? 4
                                                     : 0;
    char32_t c = length == 1   ? byte
                 : length == 2 ? byte & 0x1F
                 : length == 3 ? byte & 0x0F
                               : byte & 0x07;
    bool ok = length != 0 && i + length <= text.size();
    for (std::size_t k = 1; ok && k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      ok = (next & 0xC0) == 0x80;
      c = (c << 6) | (next & 0x3F);
    }
    if (!ok || c > 0x10FFFF || (c >= 0xD800 && c <= 0xDFFF)) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    if (c >= 0x10000) {
      c -= 0x10000;
      out.push_back(static_cast<std::uint16_t>(0xD800 + (c >> 10)));
      out.push_back(static_cast<std::uint16_t>(0xDC00 + (c & 0x3FF)));
    } else {
      out.push_back(static_cast<std::uint16_t>(c));
    }
    i += length;
  }
  return out;
}

// Variables are created with copied data (opt 0), so they own everything they point to.
Var text_var(const char* name, const std::string& text) {
  std::vector<std::uint16_t> units = utf16(text);
  size_t dims[2] = {units.empty() ? 0u : 1u, units.size()};
  return Var(Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UINT16, 2, dims,
                           units.empty() ? nullptr : units.data(), 0));
}

Var doubles_var(const char* name, std::vector<double> values, std::vector<size_t> dims) {
  return Var(Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, static_cast<int>(dims.size()),
                           dims.data(), values.empty() ? nullptr : values.data(), 0));
}

// A 1 x n cell; `element(k)` makes its k-th entry.
template <class Make>
Var cell_var(const char* name, std::size_t n, Make element) {
  size_t dims[2] = {1, n};
  Var cell(Mat_VarCreate(name, MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0));
  for (std::size_t k = 0; cell && k < n; ++k) {
    Var e = element(k);
    if (!e) return Var();
    // Returns the entry replaced (none in a new cell); the cell owns `e` now.
    Mat_VarFree(Mat_VarSetCell(cell.get(), static_cast<int>(k), e.release()));
  }
  return cell;
}

Var text_cell(const char* name, const std::vector<std::string>& texts) {
  return cell_var(name, texts.size(), [&](std::size_t k) { return text_var(nullptr, texts[k]); });
}

// A 1 x 1 struct of the given fields, taking ownership of them.
Var struct_var(const char* name, std::vector<std::pair<std::string, Var>> fields) {
  std::vector<const char*> names;
  for (const auto& f : fields) names.push_back(f.first.c_str());
  names.push_back(nullptr);
  const size_t dims[2] = {1, 1};
  Var s(Mat_VarCreateStruct2(name, 2, dims, names.data()));
  for (auto& [field, value] : fields) {
    if (!s || !value) return Var();
    // Returns the field replaced (none in a new struct); the struct owns `value` now.
    Mat_VarFree(Mat_VarSetStructFieldByName(s.get(), field.c_str(), 0, value.release()));
  }
  return s;
}

// A MATLAB identifier: letters, digits and '_', a letter first, at most 63 characters.
std::string identifier(const std::string& text) {
  std::string id;
  for (const char c : text) id += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  if (id.empty() || !std::isalpha(static_cast<unsigned char>(id.front()))) id.insert(0, "x_");
  return id.substr(0, 63);
}

// The values of `t` in MATLAB's column-major order of the table's own axes.
std::vector<double> column_major(const GriddedTable& t) {
  const std::vector<std::size_t> shape = t.grid().shape();
  std::vector<double> out(t.values().size());
  for (std::size_t k = 0; k < t.values().size(); ++k) {
    std::size_t rest = k, m = 0, stride = 1;
    std::vector<std::size_t> index(shape.size());
    for (std::size_t i = shape.size(); i-- > 0;) {
      index[i] = rest % shape[i];
      rest /= shape[i];
    }
    for (std::size_t i = 0; i < shape.size(); ++i) {
      m += index[i] * stride;
      stride *= shape[i];
    }
    out[m] = t.values()[k];
  }
  return out;
}

Var table_var(const StoredTable& s) {
  const GriddedTable& t = s.table;
  const TableGrid& g = t.grid();
  std::vector<std::string> names, units, policies;
  for (const Axis& a : g.axes()) {
    names.push_back(a.name);
    units.push_back(a.unit);
    policies.emplace_back(to_string(a.out_of_range));
  }
  const std::vector<std::size_t> shape = g.shape();
  const std::vector<size_t> dims = shape.size() == 1
                                       ? std::vector<size_t>{shape[0], 1}
                                       : std::vector<size_t>(shape.begin(), shape.end());
  std::vector<std::pair<std::string, Var>> attributes;
  std::set<std::string> taken;
  for (const TableAttribute& a : s.attributes) {
    std::string field = identifier(a.name);
    while (!taken.insert(field).second) field = identifier(field + "_");
    Var value =
        std::holds_alternative<std::vector<double>>(a.values)
            ? doubles_var(field.c_str(), std::get<std::vector<double>>(a.values), {1, a.size()})
            : text_cell(field.c_str(), std::get<std::vector<std::string>>(a.values));
    attributes.emplace_back(field, std::move(value));
  }
  std::vector<std::pair<std::string, Var>> fields;
  fields.emplace_back("path", text_var("path", s.path));
  fields.emplace_back("name", text_var("name", t.name()));
  fields.emplace_back("unit", text_var("unit", t.unit()));
  fields.emplace_back("description", text_var("description", t.description()));
  fields.emplace_back("axis_names", text_cell("axis_names", names));
  fields.emplace_back("axis_units", text_cell("axis_units", units));
  fields.emplace_back("axis_out_of_range", text_cell("axis_out_of_range", policies));
  fields.emplace_back("breakpoints", cell_var("breakpoints", g.rank(), [&](std::size_t i) {
                        const std::vector<double>& b = g.axis(i).breakpoints;
                        return doubles_var(nullptr, b, {b.size(), 1});
                      }));
  fields.emplace_back("values", doubles_var("values", column_major(t), dims));
  fields.emplace_back("attributes", struct_var("attributes", std::move(attributes)));
  return struct_var(mat_variable_name(s.path).c_str(), std::move(fields));
}

}  // namespace

std::string mat_variable_name(const std::string& table_path) {
  std::string name = table_path.starts_with('/') ? table_path.substr(1) : table_path;
  std::string out;
  for (const char c : name) out += c == '/' ? std::string("__") : std::string(1, c);
  return identifier(out);
}

void write_tables_mat(const fs::path& file, const fs::path& database, const ExportLabel& label) {
  const std::vector<StoredTable> tables = read_stored_tables(database);
  write_file_atomically(file, Publish::no_clobber, [&](const fs::path& temp) {
    const std::string header = "MATLAB 5.0 MAT-file, tailsim db export of " + label.source;
    const std::unique_ptr<mat_t, MatCloser> mat(
        Mat_CreateVer(temp.c_str(), header.substr(0, 116).c_str(), MAT_FT_MAT5));
    if (!mat) throw write_error(file, "create the MAT-file");
    std::vector<std::string> names, paths;
    std::set<std::string> taken;
    for (const StoredTable& t : tables) {
      const Var v = table_var(t);
      if (!v) throw write_error(file, "build the struct of " + t.path);
      if (!taken.insert(mat_variable_name(t.path)).second) {
        InputLocation where;
        where.file = database.string();
        where.channel = t.path;
        throw InputError(std::move(where),
                         "two tables map to the MAT variable " + mat_variable_name(t.path),
                         "export to CSV instead (one file per table path)");
      }
      if (Mat_VarWrite(mat.get(), v.get(), MAT_COMPRESSION_NONE) != 0)
        throw write_error(file, "write " + t.path);
      names.push_back(mat_variable_name(t.path));
      paths.push_back(t.path);
    }
    std::vector<std::pair<std::string, Var>> fields;
    fields.emplace_back("source", text_var("source", label.source));
    fields.emplace_back("sha256", text_var("sha256", label.sha256));
    fields.emplace_back("tables", text_cell("tables", names));
    fields.emplace_back("paths", text_cell("paths", paths));
    const Var index = struct_var("tailsim_export", std::move(fields));
    if (!index || Mat_VarWrite(mat.get(), index.get(), MAT_COMPRESSION_NONE) != 0)
      throw write_error(file, "write the variable tailsim_export");
  });
}

}  // namespace tailsim::database_builder
