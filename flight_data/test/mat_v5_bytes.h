#pragma once
// Test support: MATLAB level-5 MAT-file bytes written by hand, in either byte order, so
// tests can build exactly the element they need (a big-endian file, a double stored as
// miUINT8, a byte count that lies) where matio would only write well-formed files.
// Layout as in MathWorks, "MAT-File Format": 128-byte header, then tagged data elements,
// each padded to 8 bytes.

#include <bit>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace tailsim::flight_data::test {

class MatBytes {
 public:
  explicit MatBytes(bool big_endian = false) : big_endian_(big_endian) {}

  /// The 128-byte header: text padded with blanks, no subsystem data, version, 'IM'/'MI'.
  std::string header(std::string_view text = "MATLAB 5.0 MAT-file, written by tailsim tests",
                     std::uint16_t version = 0x0100) const {
    std::string h(text.substr(0, 116));
    h.resize(116, ' ');
    h.append(8, '\0');
    h += word(version, 2);
    h += big_endian_ ? "MI" : "IM";
    return h;
  }

  /// `n` bytes of `x` in the file's byte order.
  std::string word(std::uint64_t x, int n) const {
    std::string out(static_cast<std::size_t>(n), '\0');
    for (int k = 0; k < n; ++k) {
      out[static_cast<std::size_t>(big_endian_ ? n - 1 - k : k)] = static_cast<char>(x >> (8 * k));
    }
    return out;
  }
  std::string u32(std::uint32_t x) const { return word(x, 4); }

  std::string tag(std::uint32_t type, std::uint32_t bytes) const { return u32(type) + u32(bytes); }

  /// A data element: tag, `data`, zero padding to 8 bytes.
  std::string element(std::uint32_t type, std::string_view data) const {
    std::string e = tag(type, static_cast<std::uint32_t>(data.size()));
    e += data;
    e.resize((e.size() + 7) / 8 * 8, '\0');
    return e;
  }

  /// A small data element (1-4 bytes of `data` inside the tag).
  std::string small(std::uint32_t type, std::string_view data) const {
    std::string e = word(type, 2) + word(data.size(), 2);
    if (big_endian_) e = word(data.size(), 2) + word(type, 2);
    e += data;
    e.resize(8, '\0');
    return e;
  }

  std::string doubles(std::initializer_list<double> x) const {
    std::string out;
    for (const double v : x) out += word(std::bit_cast<std::uint64_t>(v), 8);
    return out;
  }

  /// Array flags (class, complex/logical flags), dimensions and name.
  std::string array_head(std::uint8_t array_class, std::vector<std::uint32_t> dims,
                         std::string_view name, std::uint32_t flags = 0) const {
    std::string d;
    for (const std::uint32_t n : dims) d += u32(n);
    return element(6, u32(array_class | flags) + u32(0)) + element(5, d) + element(1, name);
  }

  /// An miMATRIX element holding array_head(...) and then `parts` (already elements).
  std::string matrix(std::uint8_t array_class, std::vector<std::uint32_t> dims,
                     std::string_view name, std::string_view parts) const {
    return element(14, array_head(array_class, std::move(dims), name) + std::string(parts));
  }

  /// A real double array stored as miDOUBLE.
  std::string double_matrix(std::string_view name, std::uint32_t rows, std::uint32_t cols,
                            std::initializer_list<double> column_major) const {
    return matrix(6, {rows, cols}, name, element(9, doubles(column_major)));
  }

 private:
  bool big_endian_;
};

}  // namespace tailsim::flight_data::test
