#pragma once
/// Structural check of a MATLAB level-5 MAT-file, run before matio reads it. matio trusts
/// the byte counts it finds: a truncated or bit-flipped file reads "successfully" with
/// shortened or garbage arrays. This walks the whole file first (MathWorks, "MAT-File
/// Format", level 5) and refuses it unless every element is complete and consistent:
///   - the 128-byte header: descriptive text, version 0x0100, endian indicator 'IM' or 'MI'
///     (either byte order is read); a v7.3 (HDF5-based) or level-4 file is refused with
///     one line saying how to save it;
///   - every top-level element is a variable (miMATRIX or miCOMPRESSED) that fits in the
///     file, miMATRIX byte counts are multiples of 8, the file ends where the last ends;
///   - inside each array, recursively: array flags, dimensions and name, then by class the
///     real/imaginary parts (their byte count = number of values x size of the stored type,
///     which may be smaller than the class: a double saved as miUINT8), sparse indices,
///     cell elements, struct field names and fields; every part fits its parent;
///   - miCOMPRESSED elements are inflated (zlib): a corrupt stream, one that does not end
///     inside its element, or one that inflates to more or less than the array it holds is
///     an error; the inflated array is checked the same way.
/// No allocation exceeds the file's size, or MatV5Limits::max_inflated_bytes when inflating.
/// Every fault is an InputError naming the file, the variable and the byte offset.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace tailsim::flight_data {

/// One top-level variable of a checked file.
struct MatV5Variable {
  std::string name;                 ///< as stored (may be empty)
  std::uint8_t array_class = 0;     ///< mxCLASS: 6 double, 4 char, 2 struct, 1 cell, ...
  std::vector<std::uint64_t> dims;  ///< empty for classes without a dimensions element
  bool compressed = false;          ///< stored in an miCOMPRESSED element
  std::uint64_t offset = 0;         ///< byte offset of its element in the file
};

struct MatV5Structure {
  bool big_endian = false;  ///< endian indicator 'MI': the file was written big-endian
  std::vector<MatV5Variable> variables;
};

struct MatV5Limits {
  /// Largest array one miCOMPRESSED element may inflate to (bytes). 1 GiB holds a SIDPAC
  /// fdata of 90 columns x 1.4 million samples.
  std::uint64_t max_inflated_bytes = std::uint64_t{1} << 30;
  /// Deepest nesting of cells and structs.
  int max_depth = 64;
};

/// The file's top-level variables; throws InputError for anything but a complete,
/// consistent level-5 file.
MatV5Structure check_mat_v5_structure(const std::filesystem::path& path,
                                      const MatV5Limits& limits = {});

}  // namespace tailsim::flight_data
