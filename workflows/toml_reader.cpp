#include "workflows/toml_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/input_error.h"
#include "core/nearest_name.h"
#include "core/regular_file.h"

namespace tailsim::workflows {

toml::table TomlReader::parse() const {
  // Read through RegularFile first: a missing file, a directory or a FIFO is reported as
  // such (toml++ would say only "could not be opened"), and the size is bounded.
  constexpr std::uintmax_t kMaxBytes = std::uintmax_t{16} << 20;
  const RegularFile in(file_, "the file",
                       fmt::format("check the path ({} shows a valid file)", docs_));
  const std::string text = in.read_all(kMaxBytes);
  try {
    return toml::parse(text, file_.string());
  } catch (const toml::parse_error& e) {
    fail(e.source(), {}, std::string(e.description()),
         fmt::format("fix the TOML syntax ({} shows a valid file)", docs_));
  }
}

void TomlReader::fail(const toml::source_region& where, const std::string& key,
                      const std::string& problem, const std::string& fix) const {
  InputLocation at;
  at.file = file_.string();
  if (where.begin.line > 0) at.line = where.begin.line;
  if (where.begin.column > 0) at.column = where.begin.column;
  at.channel = key;
  throw InputError(at, problem, fix);
}

void TomlReader::known(const toml::table& t, const std::vector<std::string_view>& keys,
                       const std::string& where) const {
  for (const auto& [key, node] : t) {
    if (std::find(keys.begin(), keys.end(), key.str()) != keys.end()) continue;
    std::string list;
    for (const auto k : keys) list.append(list.empty() ? "" : ", ").append(k);
    const std::vector<std::string> names(keys.begin(), keys.end());
    fail(key.source(), std::string(key.str()),
         fmt::format("unknown key '{}' in {}{}", key.str(), where, did_you_mean(key.str(), names)),
         fmt::format("use only {}", list));
  }
}

const toml::table& TomlReader::table(const toml::table& t, const char* key, bool required) const {
  static const toml::table empty;
  const toml::node* n = t.get(key);
  if (!n) {
    if (required) fail(t.source(), key, fmt::format("missing table [{}]", key), "add it");
    return empty;
  }
  if (!n->is_table())
    fail(n->source(), key, fmt::format("{} is not a table", key), "write a table");
  return *n->as_table();
}

std::vector<const toml::table*> TomlReader::tables(const toml::table& t, const char* key,
                                                   bool required) const {
  std::vector<const toml::table*> out;
  const toml::node* n = t.get(key);
  if (!n) {
    if (required) fail(t.source(), key, fmt::format("no [[{}]] entries", key), "add them");
    return out;
  }
  const toml::array* list = n->as_array();
  if (!list)
    fail(n->source(), key, fmt::format("{} is not an array of tables", key),
         fmt::format("write [[{}]]", key));
  for (const toml::node& e : *list) {
    const toml::table* entry = e.as_table();
    if (!entry)
      fail(e.source(), key, fmt::format("a {} entry is not a table", key),
           fmt::format("write [[{}]]", key));
    out.push_back(entry);
  }
  if (required && out.empty())
    fail(n->source(), key, fmt::format("no [[{}]] entries", key), "add them");
  return out;
}

std::optional<double> TomlReader::number_in(const toml::table& t, const char* key,
                                            const Range& range, bool required) const {
  const toml::node* n = t.get(key);
  if (!n) {
    if (required)
      fail(t.source(), key, fmt::format("missing key '{}'", key),
           fmt::format("add it ({}; allowed range {})", docs_, range.text()));
    return std::nullopt;
  }
  return value_in(*n, key, range);
}

double TomlReader::value_in(const toml::node& n, const std::string& key, const Range& range) const {
  // Integers through int64 (value<double>() refuses those beyond 2^53), never booleans.
  std::optional<double> v;
  if (const auto i = n.as_integer()) v = static_cast<double>(i->get());
  if (const auto f = n.as_floating_point()) v = f->get();
  if (!v)
    fail(n.source(), key, fmt::format("{} is not a number", key),
         fmt::format("write a number in the allowed range {}", range.text()));
  if (!range.contains(*v))
    fail(n.source(), key,
         fmt::format("{} = {:g} is outside the allowed range {}", key, *v, range.text()),
         fmt::format("give {} within {} ({} lists every key's range)", key, range.text(), docs_));
  return *v;
}

std::optional<std::string> TomlReader::text(const toml::table& t, const char* key,
                                            bool required) const {
  const toml::node* n = t.get(key);
  if (!n) {
    if (required) fail(t.source(), key, fmt::format("missing key '{}'", key), "add it");
    return std::nullopt;
  }
  const auto v = n->value<std::string>();
  if (!v) fail(n->source(), key, fmt::format("{} is not a string", key), "write a quoted string");
  return *v;
}

std::optional<bool> TomlReader::boolean(const toml::table& t, const char* key) const {
  const toml::node* n = t.get(key);
  if (!n) return std::nullopt;
  const auto v = n->value<bool>();
  if (!v)
    fail(n->source(), key, fmt::format("{} is not true or false", key), "write true or false");
  return *v;
}

std::filesystem::path TomlReader::relative(const std::string& p) const {
  const std::filesystem::path f(p);
  return f.is_absolute() ? f : file_.parent_path() / f;
}

}  // namespace tailsim::workflows
