#pragma once
/// Byte-order marks at the start of a text input. Spreadsheet programs and Windows editors
/// often save CSV as "UTF-8 with BOM" (EF BB BF), which is still UTF-8 text: readers drop
/// the mark so it does not become part of the first line. A UTF-16 or UTF-32 mark means the
/// file is not UTF-8 at all; readers refuse it with the fix instead of parsing NUL bytes.

#include <string_view>

namespace tailsim {

inline constexpr std::string_view kUtf8ByteOrderMark = "\xEF\xBB\xBF";

/// `text` without a leading UTF-8 byte-order mark (unchanged if it has none).
constexpr std::string_view without_utf8_bom(std::string_view text) {
  if (text.substr(0, kUtf8ByteOrderMark.size()) == kUtf8ByteOrderMark) {
    text.remove_prefix(kUtf8ByteOrderMark.size());
  }
  return text;
}

/// "UTF-32" or "UTF-16" when `text` starts with that encoding's byte-order mark (either
/// byte order), else empty.
constexpr std::string_view wide_encoding_by_bom(std::string_view text) {
  using namespace std::string_view_literals;
  if (text.starts_with("\xFF\xFE\x00\x00"sv) || text.starts_with("\x00\x00\xFE\xFF"sv)) {
    return "UTF-32";
  }
  if (text.starts_with("\xFF\xFE"sv) || text.starts_with("\xFE\xFF"sv)) return "UTF-16";
  return {};
}

}  // namespace tailsim
