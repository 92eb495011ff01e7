#include "core/quoted_text.h"

#include <array>
#include <cstdint>

namespace tailsim {
namespace {

// The length of the well-formed UTF-8 sequence at text[i] (RFC 3629: no overlong forms,
// no surrogates, nothing above U+10FFFF) and its code point; length 0 if malformed.
struct CodePoint {
  std::size_t length;
  std::uint32_t value;
};

CodePoint decode(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[i + k]); };
  const unsigned char b0 = byte(0);
  if (b0 < 0x80) return {1, b0};
  std::size_t length = 0;
  std::uint32_t value = 0;
  std::uint32_t least = 0;
  if (b0 >= 0xC2 && b0 <= 0xDF) {
    length = 2, value = b0 & 0x1Fu, least = 0x80;
  } else if (b0 >= 0xE0 && b0 <= 0xEF) {
    length = 3, value = b0 & 0x0Fu, least = 0x800;
  } else if (b0 >= 0xF0 && b0 <= 0xF4) {
    length = 4, value = b0 & 0x07u, least = 0x10000;
  } else {
    return {0, 0};
  }
  if (i + length > text.size()) return {0, 0};
  for (std::size_t k = 1; k < length; ++k) {
    if ((byte(k) & 0xC0) != 0x80) return {0, 0};
    value = (value << 6) | (byte(k) & 0x3Fu);
  }
  if (value < least || value > 0x10FFFF || (value >= 0xD800 && value <= 0xDFFF)) return {0, 0};
  return {length, value};
}

// Code points that are well formed but would still disturb a message: controls, the
// bidirectional-text controls (they reorder what a terminal shows), the line and paragraph
// separators, the byte-order mark / zero-width no-break space and noncharacters.
bool printable(std::uint32_t c) {
  if (c < 0x20 || c == 0x7F || (c >= 0x80 && c <= 0x9F)) return false;
  if (c == 0x061C || c == 0x200E || c == 0x200F) return false;
  if ((c >= 0x2028 && c <= 0x202E) || (c >= 0x2066 && c <= 0x2069)) return false;
  if (c == 0xFEFF || (c >= 0xFDD0 && c <= 0xFDEF) || (c & 0xFFFE) == 0xFFFE) return false;
  return true;
}

void append_escape(std::string& out, unsigned char b) {
  constexpr std::array<char, 16> kHex{'0', '1', '2', '3', '4', '5', '6', '7',
                                      '8', '9', 'a', 'b', 'c', 'd', 'e', 'f'};
  out += "\\x";
  out += kHex[b >> 4];
  out += kHex[b & 0x0F];
}

}  // namespace

std::string printable_text(std::string_view text, std::size_t width) {
  std::string out;
  std::size_t used = 0;
  for (std::size_t i = 0; i < text.size();) {
    const CodePoint c = decode(text, i);
    const bool keep = c.length != 0 && printable(c.value);
    const std::size_t length = keep ? c.length : (c.length == 0 ? 1 : c.length);
    const std::size_t cost = keep ? 1 : 4 * length;
    if (used + cost > width) return out + "...";
    if (keep) {
      out.append(text.substr(i, length));
    } else {
      for (std::size_t k = 0; k < length; ++k) {
        append_escape(out, static_cast<unsigned char>(text[i + k]));
      }
    }
    used += cost;
    i += length;
  }
  return out;
}

std::string quoted_text(std::string_view text, std::size_t width) {
  // append(): GCC 12 warns falsely (-Wrestrict, PR 105329) on "literal" + std::string.
  std::string out;
  out.append("'").append(printable_text(text, width)).append("'");
  return out;
}

bool is_printable_text(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const CodePoint c = decode(text, i);
    if (c.length == 0 || !printable(c.value)) return false;
    i += c.length;
  }
  return true;
}

}  // namespace tailsim
