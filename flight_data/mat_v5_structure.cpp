#include "flight_data/mat_v5_structure.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "core/input_error.h"
#include "core/quoted_text.h"
#include "flight_data/location.h"

namespace tailsim::flight_data {
namespace {

constexpr std::uint64_t kHeaderBytes = 128;
constexpr std::uint64_t kTagBytes = 8;

constexpr std::string_view kDamagedFix =
    "the file is truncated or damaged: copy it again from its source, or save it again "
    "from MATLAB (save -v7 or -v6)";

// Data types, MAT-File Format table 1-1 (8, 10 and 11 are reserved).
enum DataType : std::uint32_t {
  kInt8 = 1,
  kUint8 = 2,
  kInt16 = 3,
  kUint16 = 4,
  kInt32 = 5,
  kUint32 = 6,
  kSingle = 7,
  kDouble = 9,
  kInt64 = 12,
  kUint64 = 13,
  kMatrix = 14,
  kCompressed = 15,
  kUtf8 = 16,
  kUtf16 = 17,
  kUtf32 = 18,
};

// Array classes, MAT-File Format table 1-3.
enum ArrayClass : std::uint8_t {
  kCellClass = 1,
  kStructClass = 2,
  kObjectClass = 3,
  kCharClass = 4,
  kSparseClass = 5,
  kFunctionClass = 16,
  kOpaqueClass = 17,
};
constexpr std::uint32_t kComplexFlag = 0x0800;
constexpr std::uint32_t kLogicalFlag = 0x0200;

std::string type_name(std::uint32_t type) {
  constexpr std::array<std::string_view, 19> kNames{
      "",         "miINT8",   "miUINT8",  "miINT16",      "miUINT16", "miINT32",
      "miUINT32", "miSINGLE", "",         "miDOUBLE",     "",         "",
      "miINT64",  "miUINT64", "miMATRIX", "miCOMPRESSED", "miUTF8",   "miUTF16",
      "miUTF32"};
  if (type < kNames.size() && !kNames[type].empty()) return std::string(kNames[type]);
  return "data type " + std::to_string(type);
}

std::string hex16(std::uint16_t x) {
  constexpr std::string_view kHex = "0123456789abcdef";
  std::string text = "0x";
  for (int shift = 12; shift >= 0; shift -= 4) text += kHex[(x >> shift) & 0xF];
  return text;
}

bool known_type(std::uint32_t type) { return type < 19 && type_name(type).starts_with("mi"); }

// Bytes per value of a numeric stored type; 0 for the others.
std::uint64_t value_bytes(std::uint32_t type) {
  switch (type) {
    case kInt8:
    case kUint8: return 1;
    case kInt16:
    case kUint16: return 2;
    case kInt32:
    case kUint32:
    case kSingle: return 4;
    case kDouble:
    case kInt64:
    case kUint64: return 8;
    default: return 0;
  }
}

bool integer_type(std::uint32_t type) {
  return value_bytes(type) != 0 && type != kSingle && type != kDouble;
}

std::string class_name(std::uint8_t c) {
  constexpr std::array<std::string_view, 18> kNames{
      "",      "cell",  "struct", "object", "char",   "sparse", "double", "single",   "int8",
      "uint8", "int16", "uint16", "int32",  "uint32", "int64",  "uint64", "function", "opaque"};
  if (c >= 1 && c < kNames.size()) return std::string(kNames[c]);
  return "class " + std::to_string(c);
}

std::uint64_t padded(std::uint64_t bytes) { return (bytes + 7) / 8 * 8; }

std::string bytes_text(std::uint64_t n) {
  return std::to_string(n) + (n == 1 ? " byte" : " bytes");
}

std::string dims_text(const std::vector<std::uint64_t>& dims) {
  std::string text;
  for (const std::uint64_t d : dims) text += (text.empty() ? "" : " x ") + std::to_string(d);
  return text;
}

// The product of `dims`, nullopt when it overflows 64 bits.
std::optional<std::uint64_t> product(const std::vector<std::uint64_t>& dims) {
  std::uint64_t n = 1;
  for (const std::uint64_t d : dims) {
    if (d != 0 && n > UINT64_MAX / d) return std::nullopt;
    n *= d;
  }
  return n;
}

// Reads multi-byte numbers in the file's byte order, whatever the host's.
struct ByteOrder {
  bool big_endian = false;
  std::uint64_t word(const unsigned char* p, int n) const {
    std::uint64_t x = 0;
    for (int k = 0; k < n; ++k) {
      x |= std::uint64_t{p[big_endian ? n - 1 - k : k]} << (8 * k);
    }
    return x;
  }
  std::uint32_t u32(const unsigned char* p) const { return static_cast<std::uint32_t>(word(p, 4)); }
};

// What the checks read from: the file, or an inflated miCOMPRESSED element in memory.
class Bytes {
 public:
  virtual ~Bytes() = default;
  virtual std::uint64_t size() const = 0;
  /// out.size() bytes from `offset`; the caller keeps them inside size().
  virtual void read(std::uint64_t offset, std::span<unsigned char> out) = 0;
};

class FileBytes final : public Bytes {
 public:
  FileBytes(const std::filesystem::path& path, const std::string& file)
      : in_(path, std::ios::binary), file_(file) {
    std::error_code ec;
    size_ = std::filesystem::file_size(path, ec);
    if (!in_ || ec) {
      throw InputError(in_file(file_), "cannot read the file",
                       "check the path and that it is a readable file");
    }
  }
  std::uint64_t size() const override { return size_; }
  void read(std::uint64_t offset, std::span<unsigned char> out) override {
    in_.clear();
    in_.seekg(static_cast<std::streamoff>(offset));
    in_.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(out.size()));
    if (static_cast<std::size_t>(in_.gcount()) != out.size()) {
      throw InputError(in_file(file_), "the file became shorter while it was read",
                       "read it again when nothing is writing it");
    }
  }

 private:
  std::ifstream in_;
  std::string file_;
  std::uint64_t size_ = 0;
};

class BufferBytes final : public Bytes {
 public:
  explicit BufferBytes(std::span<const unsigned char> data) : data_(data) {}
  std::uint64_t size() const override { return data_.size(); }
  void read(std::uint64_t offset, std::span<unsigned char> out) override {
    std::copy_n(data_.begin() + static_cast<std::ptrdiff_t>(offset), out.size(), out.begin());
  }

 private:
  std::span<const unsigned char> data_;
};

// One data element: its 8-byte tag, or the 8-byte small-element form (up to 4 data bytes
// in the tag's second half).
struct Element {
  std::uint64_t offset = 0;  // of the tag
  std::uint32_t type = 0;
  std::uint64_t bytes = 0;  // data bytes, padding not counted
  bool small = false;
  std::uint64_t data() const { return offset + (small ? 4 : kTagBytes); }
  std::uint64_t end() const { return data() + bytes; }
  std::uint64_t next() const { return small ? offset + kTagBytes : end() + padded(bytes) - bytes; }
};

// The region an element must fit in, for messages: "the file", "its array", ...
struct Parent {
  std::uint64_t end;
  std::string_view name;
};

// Where a part sits, for messages: the top-level variable and the path below it.
struct Place {
  std::string variable;  // as stored; printable_text() before it goes into a message
  std::string path;      // below it: "field 'varlab', cell 3 of 90", already printable
};

// A place below `p`: its path and then `what`.
Place below(const Place& p, const std::string& what) {
  return {p.variable, p.path.empty() ? what : p.path + ", " + what};
}

// Walks the elements in `bytes`: the file, or (`inflated`) the data of one miCOMPRESSED
// element, which may be shorter than its array element declares (then a part runs past
// its end).
class Walker {
 public:
  Walker(Bytes& bytes, ByteOrder order, std::string file, std::string frame,
         const MatV5Limits& limits, bool inflated = false)
      : bytes_(bytes),
        order_(order),
        file_(std::move(file)),
        frame_(std::move(frame)),
        limits_(limits),
        inflated_(inflated) {}

  [[noreturn]] void fail(const Place& place, const std::string& problem,
                         std::string_view fix = kDamagedFix) const {
    throw InputError(in_file(file_, printable_text(place.variable)),
                     place.path.empty() ? problem : place.path + ": " + problem, std::string(fix));
  }

  std::string at(std::uint64_t offset) const { return "byte " + std::to_string(offset) + frame_; }

  std::vector<unsigned char> read(std::uint64_t offset, std::uint64_t n) {
    std::vector<unsigned char> out(n);  // callers keep n inside an element that fits
    bytes_.read(offset, out);
    return out;
  }

  /// The element whose tag is at `offset`, which must fit (tag, data and padding) in
  /// `parent`. `what` names it for messages: "the dimensions", "cell 3 of 90", ...
  Element element(std::uint64_t offset, const Parent& parent, const Place& place,
                  const std::string& what) {
    if (offset + kTagBytes > parent.end) {
      fail(place, what + " at " + at(offset) + " needs an 8-byte tag, but " +
                      std::string(parent.name) + " ends " +
                      bytes_text(parent.end - std::min(offset, parent.end)) + " later");
    }
    const std::string_view data = inflated_ ? "the inflated data" : "the file";
    if (offset + kTagBytes > bytes_.size()) {
      fail(place, what + " at " + at(offset) + " runs past the end of " + std::string(data));
    }
    const std::vector<unsigned char> tag = read(offset, kTagBytes);
    Element e;
    e.offset = offset;
    const std::uint32_t first = order_.u32(tag.data());
    if ((first >> 16) != 0) {
      e.small = true;
      e.type = first & 0xFFFF;
      e.bytes = first >> 16;
      if (e.bytes > 4) {
        fail(place, what + " at " + at(offset) + " is a small element of " + bytes_text(e.bytes) +
                        " (at most 4 fit)");
      }
    } else {
      e.type = first;
      e.bytes = order_.u32(tag.data() + 4);
    }
    if (!known_type(e.type)) {
      fail(place, what + " at " + at(offset) + " has an unknown " + type_name(e.type));
    }
    if (!e.small && e.bytes > parent.end - e.data()) {
      fail(place, what + " at " + at(offset) + " declares " + bytes_text(e.bytes) + ", but " +
                      std::string(parent.name) + " has " + bytes_text(parent.end - e.data()) +
                      " after its tag");
    }
    if (e.next() > parent.end) {
      fail(place, what + " at " + at(offset) + " is not padded to 8 bytes inside " +
                      std::string(parent.name));
    }
    // (An array element's parts are checked one by one, for the clearer message.)
    if (e.next() > bytes_.size() && e.type != kMatrix) {
      fail(place, what + " at " + at(offset) + " runs past the end of " + std::string(data));
    }
    return e;
  }

  /// element() of one of the `types`.
  Element part(std::uint64_t offset, const Parent& parent, const Place& place,
               const std::string& what, std::initializer_list<std::uint32_t> types) {
    const Element e = element(offset, parent, place, what);
    if (std::find(types.begin(), types.end(), e.type) == types.end()) {
      std::string expected;
      for (const std::uint32_t t : types)
        expected += (expected.empty() ? "" : " or ") + type_name(t);
      fail(place,
           what + " at " + at(offset) + " is " + type_name(e.type) + ", expected " + expected);
    }
    return e;
  }

  /// Checks the miMATRIX element `m` and everything in it; `depth` 0 is a top-level
  /// variable (its name starts the place).
  MatV5Variable matrix(const Element& m, Place place, int depth) {
    MatV5Variable v;
    if (depth > limits_.max_depth) {
      fail(place,
           "cells and structs nest deeper than " + std::to_string(limits_.max_depth) + " levels");
    }
    if (m.bytes % 8 != 0) {
      fail(place, "the array element at " + at(m.offset) + " holds " + bytes_text(m.bytes) +
                      ", not a multiple of 8");
    }
    if (m.bytes == 0) return v;  // an empty array in a cell or field, as MATLAB writes it
    const Parent parent{m.end(), "its array"};
    std::uint64_t offset = m.data();

    const Element flags = part(offset, parent, place, "the array flags", {kUint32});
    if (flags.bytes != 8) {
      fail(place, "the array flags at " + at(offset) + " hold " + bytes_text(flags.bytes) +
                      ", expected 8");
    }
    const std::vector<unsigned char> f = read(flags.data(), 8);
    const std::uint32_t flag_word = order_.u32(f.data());
    const std::uint8_t cls = flag_word & 0xFF;
    const bool complex = (flag_word & kComplexFlag) != 0;
    v.array_class = cls;
    if (cls < kCellClass || cls > kOpaqueClass) {
      fail(place, "the array flags at " + at(offset) + " name an unknown array class " +
                      std::to_string(cls));
    }
    offset = flags.next();

    if (cls == kOpaqueClass || cls == kFunctionClass) {
      // MATLAB objects and function handles: a layout of their own; check that every
      // part fits, and any arrays in them.
      return opaque(offset, parent, std::move(place), depth, v);
    }

    const Element dims = part(offset, parent, place, "the dimensions", {kInt32});
    if (dims.bytes % 4 != 0 || dims.bytes < 8) {
      fail(place, "the dimensions at " + at(offset) + " hold " + bytes_text(dims.bytes) +
                      ", not two or more 4-byte sizes");
    }
    const std::vector<unsigned char> d = read(dims.data(), dims.bytes);
    for (std::size_t k = 0; k < d.size(); k += 4) {
      const auto size = static_cast<std::int32_t>(order_.u32(d.data() + k));
      if (size < 0) {
        fail(place,
             "the dimensions at " + at(offset) + " hold a negative size " + std::to_string(size));
      }
      v.dims.push_back(static_cast<std::uint64_t>(size));
    }
    offset = dims.next();

    const Element name = part(offset, parent, place, "the name", {kInt8});
    const std::vector<unsigned char> n = read(name.data(), name.bytes);
    v.name.assign(n.begin(), n.end());
    offset = name.next();
    if (depth == 0) {
      place.variable = v.name;
      place = {v.name, v.name.empty() ? place.path : ""};  // the error's channel names it
    }

    const std::optional<std::uint64_t> count = product(v.dims);
    if (!count) fail(place, "the dimensions " + dims_text(v.dims) + " overflow 64 bits");
    const bool logical = (flag_word & kLogicalFlag) != 0;
    std::uint64_t matio_excess = 0;  // see values()
    if (cls == kCellClass) {
      for (std::uint64_t k = 0; k < *count; ++k) {
        const std::string what = "cell " + std::to_string(k + 1) + " of " + std::to_string(*count);
        const Element c = part(offset, parent, place, what, {kMatrix});
        matrix(c, below(place, what), depth + 1);
        offset = c.next();
      }
    } else if (cls == kStructClass || cls == kObjectClass) {
      if (cls == kObjectClass) {
        offset = part(offset, parent, place, "the class name", {kInt8}).next();
      }
      offset = fields(offset, parent, place, *count, depth);
    } else if (cls == kSparseClass) {
      offset = sparse(offset, parent, place, v.dims, complex, logical);
    } else {
      offset = values(offset, parent, place, "the real part", cls, *count, matio_excess);
      if (complex) {
        offset = values(offset, parent, place, "the imaginary part", cls, *count, matio_excess);
      }
    }
    const std::uint64_t used = offset - m.data();
    if (used != m.bytes && inflated_ && matio_excess != 0 && m.bytes == used + matio_excess) {
      fail(place,
           "the char array at " + at(m.offset) + " declares " + bytes_text(m.bytes) +
               " but its parts fill " + std::to_string(used) +
               ": matio 1.5 writes compressed miUTF8 text so, and then misreads what follows it",
           "save the file without compression (matio: MAT_COMPRESSION_NONE), or from MATLAB");
    }
    if (used != m.bytes) {
      fail(place, "the array element at " + at(m.offset) + " declares " + bytes_text(m.bytes) +
                      " but its parts fill " + std::to_string(used));
    }
    return v;
  }

 private:
  // A numeric (or char) part of `count` values: the byte count must be count x the size
  // of the stored type, which may be smaller than the class's (MATLAB saves a double
  // array of small integers as miUINT8). For compressed miUTF8 text, adds to
  // `matio_excess` what matio 1.5's writer would declare too much (it sizes the text at
  // 2 bytes per character), so that this known fault gets its own message.
  std::uint64_t values(std::uint64_t offset, const Parent& parent, const Place& place,
                       const std::string& what, std::uint8_t cls, std::uint64_t count,
                       std::uint64_t& matio_excess) {
    const Element e = element(offset, parent, place, what);
    const std::string here = what + " at " + at(offset);
    if (cls == kCharClass && (e.type == kUtf8 || e.type == kUtf16 || e.type == kUtf32)) {
      // Characters of 1-4 (UTF-8), 2 or 4 (UTF-16) and 4 (UTF-32) bytes.
      const std::uint64_t unit = e.type == kUtf8 ? 1 : e.type == kUtf16 ? 2 : 4;
      const bool fits = count <= e.bytes / unit && e.bytes % unit == 0 &&
                        (count == 0 ? e.bytes == 0 : e.bytes / 4 <= count);
      if (!fits) {
        fail(place, here + " holds " + bytes_text(e.bytes) + " of " + type_name(e.type) +
                        ", which cannot be " + std::to_string(count) + " characters");
      }
      if (inflated_ && e.type == kUtf8 && padded(2 * count) > padded(e.bytes)) {
        matio_excess += padded(2 * count) - padded(e.bytes);
      }
      return e.next();
    }
    const std::uint64_t size = value_bytes(e.type);
    if (size == 0) fail(place, here + " is " + type_name(e.type) + ", not a numeric type");
    if (count > UINT64_MAX / size || e.bytes != count * size) {
      fail(place,
           here + " holds " + bytes_text(e.bytes) + ", but " + std::to_string(count) + " " +
               class_name(cls) + " values stored as " + type_name(e.type) + " (" +
               bytes_text(size) + " each) need " +
               (count > UINT64_MAX / size ? std::string("more") : std::to_string(count * size)));
    }
    return e.next();
  }

  // Struct and object fields: the field-name length, the names, then each element's fields.
  std::uint64_t fields(std::uint64_t offset, const Parent& parent, const Place& place,
                       std::uint64_t count, int depth) {
    const Element length = part(offset, parent, place, "the field-name length", {kInt32});
    if (length.bytes != 4) {
      fail(place, "the field-name length at " + at(offset) + " holds " + bytes_text(length.bytes) +
                      ", expected 4");
    }
    const auto width = static_cast<std::int32_t>(order_.u32(read(length.data(), 4).data()));
    offset = length.next();
    const Element names = part(offset, parent, place, "the field names", {kInt8});
    if (width <= 0 || names.bytes % static_cast<std::uint64_t>(width) != 0) {
      fail(place, "the field names at " + at(offset) + " hold " + bytes_text(names.bytes) +
                      ", not a whole number of " + std::to_string(width) + "-byte names");
    }
    const std::vector<unsigned char> text = read(names.data(), names.bytes);
    std::vector<std::string> field;
    for (std::size_t k = 0; k < text.size(); k += static_cast<std::size_t>(width)) {
      const auto first = text.begin() + static_cast<std::ptrdiff_t>(k);
      const auto last = std::find(first, first + width, '\0');
      field.emplace_back(first, last);
    }
    offset = names.next();
    if (field.empty()) return offset;
    for (std::uint64_t k = 0; k < count; ++k) {
      for (const std::string& name : field) {
        std::string what = "field " + quoted_text(name);
        if (count > 1) what += " of element " + std::to_string(k + 1);
        const Element e = part(offset, parent, place, what, {kMatrix});
        matrix(e, below(place, what), depth + 1);
        offset = e.next();
      }
    }
    return offset;
  }

  // Sparse: row indices, column starts (one per column and one more), values (no more
  // than indices; absent for a logical array), imaginary values if complex.
  std::uint64_t sparse(std::uint64_t offset, const Parent& parent, const Place& place,
                       const std::vector<std::uint64_t>& dims, bool complex, bool logical) {
    if (dims.size() != 2) fail(place, "a sparse array of " + dims_text(dims) + " (not 2-D)");
    const auto indices = [&](const std::string& what) {
      const Element e = element(offset, parent, place, what);
      if (!integer_type(e.type) || e.bytes % value_bytes(e.type) != 0) {
        fail(place, what + " at " + at(offset) + " are " + bytes_text(e.bytes) + " of " +
                        type_name(e.type) + ", not whole integers");
      }
      offset = e.next();
      return e.bytes / value_bytes(e.type);
    };
    const std::uint64_t rows = indices("the row indices");
    const std::uint64_t starts = indices("the column starts");
    if (starts != dims[1] + 1) {
      fail(place, "the column starts hold " + std::to_string(starts) + " values; " +
                      std::to_string(dims[1]) + " columns need " + std::to_string(dims[1] + 1));
    }
    if (logical && offset == parent.end) return offset;
    const auto numbers = [&](const std::string& what) {
      const Element e = element(offset, parent, place, what);
      const std::uint64_t size = value_bytes(e.type);
      if (size == 0 || e.bytes % size != 0 || e.bytes / size > rows) {
        fail(place, what + " at " + at(offset) + " are " + bytes_text(e.bytes) + " of " +
                        type_name(e.type) + ", not up to " + std::to_string(rows) +
                        " numbers (one per row index)");
      }
      offset = e.next();
    };
    numbers("the values");
    if (complex) numbers("the imaginary values");
    return offset;
  }

  MatV5Variable opaque(std::uint64_t offset, const Parent& parent, Place place, int depth,
                       MatV5Variable v) {
    bool named = false;
    while (offset < parent.end) {
      const Element e = element(offset, parent, place, "a part");
      if (e.type == kMatrix) {
        matrix(e, place, depth + 1);
      } else if (e.type == kInt8 && !named) {
        const std::vector<unsigned char> n = read(e.data(), e.bytes);
        v.name.assign(n.begin(), n.end());
        named = true;
        if (depth == 0) {
          place.variable = v.name;
          place = {v.name, v.name.empty() ? place.path : ""};  // the error's channel names it
        }
      }
      offset = e.next();
    }
    return v;
  }

  Bytes& bytes_;
  ByteOrder order_;
  std::string file_;
  std::string frame_;
  const MatV5Limits& limits_;
  bool inflated_;
};

// The name of the array whose miMATRIX data starts at `data`, if its flags, dimensions and
// name are inside `bytes` (a cut or damaged variable), else "".
std::string peek_name(Bytes& bytes, ByteOrder order, std::uint64_t data) {
  try {
    const MatV5Limits limits;
    Walker peek(bytes, order, "", "", limits);
    const Parent all{bytes.size(), ""};
    const Place none;
    std::uint64_t at = peek.element(data, all, none, "").next();  // array flags
    at = peek.element(at, all, none, "").next();                  // dimensions
    const Element name = peek.element(at, all, none, "");
    if (name.type != kInt8) return "";
    const std::vector<unsigned char> raw = peek.read(name.data(), name.bytes);
    return {raw.begin(), raw.end()};
  } catch (const InputError&) {
    return "";
  }
}

Place named(const std::string& name) { return {name, ""}; }

// The zlib stream of an miCOMPRESSED element, inflated: exactly one miMATRIX element of
// at most limits.max_inflated_bytes. The output grows with what the stream really gives,
// so a forged size never allocates more than that.
std::vector<unsigned char> inflate_element(Bytes& file, const Element& e, const Walker& walker,
                                           const MatV5Limits& limits, ByteOrder order) {
  z_stream zs{};
  if (inflateInit(&zs) != Z_OK) throw std::bad_alloc();
  struct End {
    z_stream* zs;
    ~End() { inflateEnd(zs); }
  } end{&zs};

  std::vector<unsigned char> out;
  std::uint64_t produced = 0;  // inflated bytes
  const std::string here = "the compressed variable at " + walker.at(e.offset);
  // Errors name the variable when enough of it inflated to show its name.
  const auto fail = [&](const std::string& problem) {
    std::string name;
    if (produced >= kTagBytes) {
      BufferBytes so_far(std::span(out.data(), static_cast<std::size_t>(produced)));
      name = peek_name(so_far, order, kTagBytes);
    }
    walker.fail(named(name), problem);
  };
  constexpr std::size_t kChunk = 1 << 16;
  std::vector<unsigned char> in(static_cast<std::size_t>(std::min<std::uint64_t>(kChunk, e.bytes)));
  std::uint64_t read = 0;                 // compressed bytes read from the file
  std::optional<std::uint64_t> declared;  // 8 + the inflated miMATRIX's byte count
  int status = Z_OK;
  while (status != Z_STREAM_END) {
    if (zs.avail_in == 0) {
      if (read == e.bytes) {
        fail(here + ": its zlib stream does not end inside its " + bytes_text(e.bytes) +
             " (inflated " + bytes_text(produced) + ")");
      }
      const auto n = static_cast<std::size_t>(std::min<std::uint64_t>(in.size(), e.bytes - read));
      file.read(e.data() + read, std::span(in.data(), n));
      read += n;
      zs.next_in = in.data();
      zs.avail_in = static_cast<uInt>(n);
    }
    // One byte beyond what is allowed, to notice a stream that inflates to more.
    const std::uint64_t allowed = declared.value_or(limits.max_inflated_bytes);
    if (produced == out.size()) {
      const std::uint64_t grown = std::max<std::uint64_t>(2 * out.size(), kChunk);
      out.resize(static_cast<std::size_t>(std::min(grown, allowed + 1)));
    }
    zs.next_out = out.data() + produced;
    zs.avail_out = static_cast<uInt>(std::min<std::uint64_t>(out.size() - produced, UINT32_MAX));
    const uInt before = zs.avail_out;
    status = inflate(&zs, Z_NO_FLUSH);
    produced += before - zs.avail_out;
    if (status != Z_OK && status != Z_STREAM_END && status != Z_BUF_ERROR) {
      fail(here + ": its zlib stream is corrupt (" +
           std::string(zs.msg != nullptr ? zs.msg : zError(status)) + ")");
    }
    if (!declared && produced >= kTagBytes) {
      const std::uint32_t type = order.u32(out.data());
      const std::uint64_t bytes = order.u32(out.data() + 4);
      if (type != kMatrix) {
        fail(here + " inflates to " + type_name(type) + ", expected one miMATRIX");
      }
      if (bytes > limits.max_inflated_bytes - kTagBytes) {
        fail(here + " declares an array of " + bytes_text(bytes) + ", more than the " +
             bytes_text(limits.max_inflated_bytes) + " one variable may inflate to");
      }
      declared = kTagBytes + bytes;
    }
    if (produced > declared.value_or(limits.max_inflated_bytes)) {
      fail(here + " inflates to more than the " +
           bytes_text(declared.value_or(limits.max_inflated_bytes)) +
           (declared ? " its array declares" : " one variable may inflate to"));
    }
  }
  if (!declared) {
    fail(here + ": its zlib stream ends after " + bytes_text(produced) +
         ", less than one element tag");
  }
  // What follows the stream in the element may only be zero padding to 8 bytes.
  const std::uint64_t rest = zs.avail_in + (e.bytes - read);
  bool zeros = rest < 8;
  if (zeros && rest > 0) {
    std::vector<unsigned char> tail(rest);
    file.read(e.end() - rest, tail);
    zeros = std::all_of(tail.begin(), tail.end(), [](unsigned char b) { return b == 0; });
  }
  if (!zeros) {
    fail(here + " holds " + bytes_text(rest) + " after the end of its zlib stream");
  }
  out.resize(static_cast<std::size_t>(produced));
  return out;
}

// MATLAB's rule: a level-5 file's text never has a zero in its first 4 bytes; a level-4
// file starts with the type word MOPT (M: byte order 0-4, O: 0, P: 0-5, T: 0-2), then
// rows, columns, imaginary flag (0 or 1) and the name length, as 32-bit integers.
bool looks_like_level4(std::span<const unsigned char> head) {
  if (head.size() < 20) return false;
  for (const bool big : {false, true}) {
    const ByteOrder order{big};
    const auto word = [&](int k) {
      return static_cast<std::int32_t>(order.u32(head.data() + 4 * k));
    };
    const std::int32_t mopt = word(0);
    const bool type_ok = mopt >= 0 && mopt < 5000 && (mopt / 100) % 10 == 0 &&
                         (mopt / 10) % 10 <= 5 && mopt % 10 <= 2;
    if (type_ok && word(1) >= 0 && word(2) >= 0 && (word(3) == 0 || word(3) == 1) && word(4) >= 1 &&
        word(4) <= 4096) {
      return true;
    }
  }
  return false;
}

}  // namespace

MatV5Structure check_mat_v5_structure(const std::filesystem::path& path,
                                      const MatV5Limits& limits) {
  const std::string file = path.string();
  FileBytes bytes(path, file);
  const std::uint64_t size = bytes.size();
  std::vector<unsigned char> head(static_cast<std::size_t>(std::min(size, kHeaderBytes)));
  bytes.read(0, head);

  const std::string_view text(reinterpret_cast<const char*>(head.data()),
                              std::min<std::size_t>(head.size(), 116));
  const std::string_view endian =
      size >= kHeaderBytes ? std::string_view(reinterpret_cast<const char*>(&head[126]), 2)
                           : std::string_view();
  const bool indicator = endian == "IM" || endian == "MI";
  const ByteOrder order{endian == "MI"};
  const auto version = indicator ? static_cast<std::uint16_t>(order.word(&head[124], 2)) : 0;
  const bool zero_in_first_four =
      head.size() < 4 || std::find(head.begin(), head.begin() + 4, 0) != head.begin() + 4;
  if (text.starts_with("MATLAB 7.3 MAT-file") || version == 0x0200) {
    throw InputError(in_file(file),
                     "a MATLAB v7.3 MAT-file (HDF5-based); tailsim reads level-5 MAT-files",
                     "save it from MATLAB with -v7 or -v6");
  }
  if ((zero_in_first_four || !indicator) && looks_like_level4(head)) {
    throw InputError(in_file(file),
                     "a MATLAB level-4 MAT-file; tailsim reads level-5 MAT-files (SIDPAC's)",
                     "save it from MATLAB with -v7 or -v6");
  }
  if (!indicator) {
    throw InputError(in_file(file), "not a MATLAB .mat file",
                     "give a MATLAB level-5 .mat file holding SIDPAC's t and fdata");
  }
  if (version != 0x0100) {
    throw InputError(
        in_file(file),
        "the MAT-file header gives version " + hex16(version) + "; level-5 files have 0x0100",
        std::string(kDamagedFix));
  }
  if (zero_in_first_four) {
    throw InputError(in_file(file), "the MAT-file header text starts with a zero byte",
                     std::string(kDamagedFix));
  }

  MatV5Structure structure;
  structure.big_endian = order.big_endian;
  Walker walker(bytes, order, file, "", limits);
  for (std::uint64_t offset = kHeaderBytes; offset < size;) {
    const Place unnamed{"", "the variable at byte " + std::to_string(offset)};
    if (offset + kTagBytes > size) {
      walker.fail({}, "the file ends " + bytes_text(size - offset) + " into the tag of the " +
                          "element at byte " + std::to_string(offset) + ": it is truncated");
    }
    const std::vector<unsigned char> tag = walker.read(offset, kTagBytes);
    const std::uint32_t type = order.u32(tag.data());
    const std::uint64_t declared = order.u32(tag.data() + 4);
    if (type != kMatrix && type != kCompressed) {
      walker.fail({}, "the element at byte " + std::to_string(offset) + " is " + type_name(type) +
                          ", where a variable (miMATRIX or miCOMPRESSED) " + "belongs");
    }
    if (declared > size - offset - kTagBytes) {
      // Name the variable if its name made it into the file.
      const Place place = named(type == kMatrix ? peek_name(bytes, order, offset + kTagBytes) : "");
      walker.fail(place, "the file ends inside the element at byte " + std::to_string(offset) +
                             ": it declares " + bytes_text(declared) + ", the file holds " +
                             bytes_text(size - offset - kTagBytes) +
                             " after its tag (the file is truncated)");
    }
    Element e;  // the top level is not padded after an miCOMPRESSED element
    e.offset = offset;
    e.type = type;
    e.bytes = declared;
    MatV5Variable v;
    if (type == kMatrix) {
      if (e.bytes == 0) walker.fail(unnamed, "the array element is empty");
      v = walker.matrix(e, unnamed, 0);
    } else {
      const std::vector<unsigned char> inflated = inflate_element(bytes, e, walker, limits, order);
      BufferBytes memory(inflated);
      Walker inner(memory, order, file, " of the data inflated from byte " + std::to_string(offset),
                   limits, true);
      // The tag's byte count bounds the parts; the inflated data must end where they do.
      const Element m = inner.element(0, {kTagBytes + order.u32(inflated.data() + 4), "its array"},
                                      unnamed, "the compressed variable");
      if (m.bytes == 0) inner.fail(unnamed, "the compressed array element is empty");
      v = inner.matrix(m, unnamed, 0);
      if (m.end() != memory.size()) {  // (the parts fit, so the stream holds no more)
        inner.fail(named(v.name), "its zlib stream ends after " + bytes_text(memory.size()) +
                                      " of the " + bytes_text(m.end()) + " its array declares");
      }
      v.compressed = true;
    }
    v.offset = offset;
    structure.variables.push_back(std::move(v));
    offset = type == kMatrix ? e.next() : e.end();
  }

  // The subsystem data offset (bytes 116-123): zeros or blanks when unused, else the
  // start of a variable.
  const std::uint64_t subsystem = order.word(&head[116], 8);
  if (subsystem != 0 && subsystem != 0x2020202020202020u &&
      std::none_of(structure.variables.begin(), structure.variables.end(),
                   [&](const MatV5Variable& v) { return v.offset == subsystem; })) {
    throw InputError(in_file(file),
                     "the header's subsystem data offset " + std::to_string(subsystem) +
                         " is not the start of a variable",
                     std::string(kDamagedFix));
  }
  return structure;
}

}  // namespace tailsim::flight_data
