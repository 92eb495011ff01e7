#pragma once
/// Strict reading of tailsim's TOML files (build and pipeline campaigns): every problem is
/// an InputError naming the file, line, column and key, with the fix. An unknown key is an
/// error (a misspelt option must not be ignored silently).

#include <toml++/toml.h>

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tailsim::workflows {

class TomlReader {
 public:
  explicit TomlReader(std::filesystem::path file) : file_(std::move(file)) {}

  /// The parsed file; a syntax error names the line and column. `docs` is the page that
  /// shows a valid file (for the fix).
  toml::table parse(std::string_view docs) const;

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

  std::optional<double> number(const toml::table& t, const char* key, bool required = false) const;
  double need(const toml::table& t, const char* key) const { return *number(t, key, true); }
  std::optional<std::string> text(const toml::table& t, const char* key,
                                  bool required = false) const;
  std::optional<bool> boolean(const toml::table& t, const char* key) const;

  /// `p` relative to the file's folder unless absolute.
  std::filesystem::path relative(const std::string& p) const;

  std::string file() const { return file_.string(); }

 private:
  std::filesystem::path file_;
};

}  // namespace tailsim::workflows
