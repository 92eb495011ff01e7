#pragma once
/// Strict reading of tailsim's TOML files (build and pipeline campaigns, sim cases, model
/// files): every problem is an InputError naming the file, line, column and key, with the
/// fix. An unknown key is an error (a misspelt option must not be ignored silently), and so
/// is a number outside its allowed range (range.h): there is no unchecked number reader.

#include <toml++/toml.h>

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "workflows/range.h"

namespace tailsim::workflows {

class TomlReader {
 public:
  /// `docs` is the page that describes the file format (named in the fixes).
  TomlReader(std::filesystem::path file, std::string docs)
      : file_(std::move(file)), docs_(std::move(docs)) {}

  /// The parsed file; a syntax error names the line and column.
  toml::table parse() const;

  [[noreturn]] void fail(const toml::source_region& where, const std::string& key,
                         const std::string& problem, const std::string& fix) const;

  /// Fails on the first key of `t` that is not in `keys`; `where` names the table.
  void known(const toml::table& t, const std::vector<std::string_view>& keys,
             const std::string& where) const;

  /// The sub-table `key` (an empty table when absent and not required).
  const toml::table& table(const toml::table& t, const char* key, bool required = true) const;
  /// The array of tables `key` ([[key]]); empty when absent and not required.
  std::vector<const toml::table*> tables(const toml::table& t, const char* key,
                                         bool required = true) const;

  /// The number `key` of `t` (an integer or a float) in `range`: anything else (not a
  /// number, nan, inf, outside the range) fails naming the key and "allowed range lo..hi
  /// unit". nullopt when absent and not required.
  std::optional<double> number_in(const toml::table& t, const char* key, const Range& range,
                                  bool required = false) const;
  double need_in(const toml::table& t, const char* key, const Range& range) const {
    return *number_in(t, key, range, true);
  }
  /// The number `node` holds (an array element, an inline table's value), `key` naming it
  /// in the error, as number_in.
  double value_in(const toml::node& node, const std::string& key, const Range& range) const;

  std::optional<std::string> text(const toml::table& t, const char* key,
                                  bool required = false) const;
  std::optional<bool> boolean(const toml::table& t, const char* key) const;

  /// `p` relative to the file's folder unless absolute.
  std::filesystem::path relative(const std::string& p) const;

  std::string file() const { return file_.string(); }
  const std::string& docs() const { return docs_; }

 private:
  std::filesystem::path file_;
  std::string docs_;
};

}  // namespace tailsim::workflows
