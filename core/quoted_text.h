#pragma once
/// File content as it may appear in an error message. Readers quote what they found (a
/// header cell, a metadata value, a variable name); that text can be anything, including
/// binary bytes that would garble a terminal or a log. printable_text() keeps printable
/// ASCII and well-formed printable UTF-8, writes every other byte as \xNN (control bytes,
/// DEL, malformed UTF-8, C1 controls, bidirectional-text controls, line and paragraph
/// separators, byte-order marks) and cuts the result at a width of about 60 characters
/// (an escape counts 4) with "..." after it. A backslash in the text is kept as it is.

#include <cstddef>
#include <string>
#include <string_view>

namespace tailsim {

/// Width of quoted text in messages, in characters (\xNN counts 4).
inline constexpr std::size_t kQuotedTextWidth = 60;

/// `text` escaped as above and cut after `width` characters ("..." marks the cut).
std::string printable_text(std::string_view text, std::size_t width = kQuotedTextWidth);

/// printable_text(text, width) in single quotes: 'alpha_deg', 'a\x00b', 'xxxx...'.
std::string quoted_text(std::string_view text, std::size_t width = kQuotedTextWidth);

/// True when printable_text(text, any width) would keep every byte as it is.
bool is_printable_text(std::string_view text);

}  // namespace tailsim
