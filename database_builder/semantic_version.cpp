#include "database_builder/semantic_version.h"

#include <charconv>
#include <string>

#include "core/input_error.h"

namespace tailsim::database_builder {
namespace {

// One number of X.Y.Z from `text` at `pos`: digits, no leading zero unless it is "0".
std::optional<std::uint32_t> number(std::string_view text, std::size_t& pos) {
  const std::size_t start = pos;
  while (pos < text.size() && text[pos] >= '0' && text[pos] <= '9') ++pos;
  if (pos == start || (text[start] == '0' && pos - start > 1)) return std::nullopt;
  std::uint32_t value = 0;
  const auto [end, ec] = std::from_chars(text.data() + start, text.data() + pos, value);
  if (ec != std::errc() || end != text.data() + pos) return std::nullopt;
  return value;
}

}  // namespace

std::string SemanticVersion::to_string() const {
  return std::to_string(major)
      .append(".")
      .append(std::to_string(minor))
      .append(".")
      .append(std::to_string(patch));
}

std::optional<SemanticVersion> parse_semantic_version(std::string_view text) {
  std::size_t pos = 0;
  SemanticVersion v;
  std::uint32_t* parts[] = {&v.major, &v.minor, &v.patch};
  for (int i = 0; i < 3; ++i) {
    if (i > 0) {
      if (pos >= text.size() || text[pos] != '.') return std::nullopt;
      ++pos;
    }
    const std::optional<std::uint32_t> n = number(text, pos);
    if (!n) return std::nullopt;
    *parts[i] = *n;
  }
  if (pos != text.size()) return std::nullopt;
  return v;
}

SemanticVersion require_semantic_version(std::string_view text) {
  const std::optional<SemanticVersion> v = parse_semantic_version(text);
  if (v) return *v;
  InputLocation where;
  where.channel = "--version";
  throw InputError(std::move(where),
                   std::string("'").append(text).append("' is not a semantic version X.Y.Z"),
                   "give three numbers without leading zeros, e.g. --version 1.0.0");
}

}  // namespace tailsim::database_builder
