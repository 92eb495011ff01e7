#pragma once
// Test support for the configuration readers: the InputError a read throws, and the check
// every such error must pass (it names the file, a line when the file is TOML, and the key).

#include <catch2/catch.hpp>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "core/input_error.h"

namespace tailsim::workflows::test {

/// The InputError `f` throws; a std::runtime_error (failing the test) if it throws none.
template <class F>
InputError config_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  throw std::runtime_error("expected an InputError, but none was thrown");
}

/// `e` names `file`, `key` and (with `line`) a line of the file.
inline void check_names(const InputError& e, const std::filesystem::path& file,
                        const std::string& key, bool line = true) {
  INFO(e.what());
  CHECK(e.where().file == file.string());
  CHECK(e.where().channel == key);
  if (line) CHECK(e.where().line.has_value());
}

/// The error of a number outside its range: names file, line and key, and the range.
inline void check_range_error(const InputError& e, const std::filesystem::path& file,
                              const std::string& key, const std::string& range) {
  check_names(e, file, key);
  INFO(e.what());
  CHECK(std::string(e.what()).find("allowed range " + range) != std::string::npos);
}

}  // namespace tailsim::workflows::test
