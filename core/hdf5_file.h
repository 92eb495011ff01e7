#pragma once
/// Thin RAII layer over the HDF5 C API (1.10+): files, groups, N-D double datasets and the
/// attribute types tailsim stores (UTF-8 strings, string arrays, doubles, double arrays,
/// 64-bit integers). Every HDF5 identifier is owned by exactly one move-only Handle and
/// closed in its destructor. HDF5's automatic error printing is silenced for the duration
/// of each call (a scoped guard restores the previous handler); any HDF5 failure, missing
/// object or wrong type becomes tailsim::InputError naming the file and the object path.
///
/// Reading untrusted files: File::open refuses anything but a regular file, checks the
/// tailsim seal (hdf5_seal.h) before HDF5 sees the file, and reads an unsealed file in a
/// child process first (hdf5_probe.h). Sizes are checked before anything is allocated: a
/// dataset's values must fit in the file (kMaxValues at most), an attribute holds at most
/// kMaxAttributeValues values.
///
/// Writing: files are built whole in memory (HDF5's core driver), sealed, and written by
/// write_file() through write_file_atomically (atomic_file.h), so a full disk or a size
/// limit is an ordinary write error: the HDF5 library never writes to disk itself.
///
/// Storage choices, so h5py and h5dump read the files plainly:
///   - strings are variable-length UTF-8 (h5py returns str, h5dump prints the text);
///   - doubles are IEEE little-endian 64-bit; integers are little-endian signed 64-bit;
///   - N-D datasets are row-major (last dimension fastest), as in C and NumPy;
///   - a 512-byte user block carries the seal (HDF5 readers skip it).
/// Attributes use HDF5's compact storage, so each attribute must stay under 64 KiB.
/// The Debian HDF5 build is not thread-safe: use this layer from one thread at a time.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/atomic_file.h"
#include "core/input_error.h"

namespace tailsim::hdf5 {

/// The most values a dataset may hold (2 GiB of doubles): larger is refused, not allocated.
inline constexpr std::size_t kMaxValues = std::size_t{1} << 28;
/// The most values an attribute may hold (strings or numbers).
inline constexpr std::size_t kMaxAttributeValues = std::size_t{1} << 20;

/// Owns one HDF5 identifier and releases it with its matching close function.
class Handle {
 public:
  using Id = std::int64_t;     ///< hid_t (checked against HDF5's definition in the .cpp)
  using Closer = int (*)(Id);  ///< H5Fclose, H5Gclose, H5Dclose, ...

  Handle() = default;
  Handle(Id id, Closer close) noexcept : id_(id), close_(close) {}
  Handle(Handle&& other) noexcept;
  Handle& operator=(Handle&& other) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle();

  Id id() const noexcept { return id_; }

 private:
  Id id_ = -1;
  Closer close_ = nullptr;
};

/// A group or dataset: something that carries attributes, located by file and path.
class Object {
 public:
  const std::string& file() const noexcept { return file_; }
  const std::string& path() const noexcept { return path_; }  ///< absolute, e.g. "/a/b"

  /// An InputError located at this object, for callers validating what they read.
  InputError error(std::string problem, std::string fix) const;

  bool has_attribute(std::string_view name) const;
  /// Names of this object's attributes, sorted by name.
  std::vector<std::string> attribute_names() const;
  /// Deletes the attribute (files being changed by updated_image); InputError if missing.
  void remove_attribute(std::string_view name) const;

  // Writers fail if the attribute already exists.
  void write_string_attribute(std::string_view name, std::string_view value) const;
  void write_strings_attribute(std::string_view name, std::span<const std::string> values) const;
  void write_double_attribute(std::string_view name, double value) const;
  void write_doubles_attribute(std::string_view name, std::span<const double> values) const;
  void write_int_attribute(std::string_view name, std::int64_t value) const;

  // Readers throw InputError if the attribute is missing or of another type or shape.
  // String readers accept fixed- and variable-length strings; scalar readers accept a
  // scalar or a one-element array; array readers accept a scalar or a 1-D array.
  std::string read_string_attribute(std::string_view name) const;
  std::vector<std::string> read_strings_attribute(std::string_view name) const;
  double read_double_attribute(std::string_view name) const;
  std::vector<double> read_doubles_attribute(std::string_view name) const;
  std::int64_t read_int_attribute(std::string_view name) const;

  Handle::Id id() const noexcept { return handle_.id(); }

 protected:
  Object(Handle handle, std::string file, std::string path)
      : handle_(std::move(handle)), file_(std::move(file)), path_(std::move(path)) {}

 private:
  Handle handle_;
  std::string file_;
  std::string path_;
};

/// A dataset of floating-point numbers (any HDF5 float type; read converted to double).
class Dataset : public Object {
 public:
  std::vector<std::size_t> dims() const;  ///< empty for a scalar dataset
  std::vector<double> read() const;       ///< all values, row-major

 private:
  friend class Group;
  using Object::Object;
};

class Group : public Object {
 public:
  /// Creates the group `path` (relative to this group), with any missing intermediate
  /// groups; fails if it already exists.
  Group create_group(std::string_view path) const;
  Group open_group(std::string_view path) const;
  Dataset open_dataset(std::string_view path) const;

  /// True if `path` (relative, may be nested) names an existing object.
  bool exists(std::string_view path) const;
  /// True if `path` names an existing group (false for datasets and missing paths).
  bool is_group(std::string_view path) const;
  /// Names of the direct members (groups and datasets), sorted by name.
  std::vector<std::string> children() const;

  /// Writes a row-major N-D dataset of shape `dims`; values.size() must equal the product
  /// of `dims` (std::invalid_argument otherwise: a caller bug, not bad input).
  Dataset write_dataset(std::string_view name, std::span<const std::size_t> dims,
                        std::span<const double> values) const;
  Dataset write_array(std::string_view name, std::span<const double> values) const;
  /// Reads a 1-D dataset; InputError if it has another rank.
  std::vector<double> read_array(std::string_view name) const;

 private:
  friend class File;
  friend void write_file(const std::filesystem::path&, Publish,
                         const std::function<void(const Group&)>&);
  friend std::string updated_image(const std::string&, const std::string&,
                                   const std::function<void(const Group&)>&);
  using Object::Object;
};

/// An HDF5 file opened read-only.
class File {
 public:
  /// InputError if the file is missing, not a regular file, not HDF5, its seal is broken,
  /// or (unsealed) the trial read in a child process failed.
  static File open(const std::filesystem::path& path);
  /// open() without the seal check and the trial read: for the trial read itself only.
  static File open_unprobed(const std::filesystem::path& path);
  Group root() const;
  const std::string& name() const noexcept { return name_; }

 private:
  File(Handle handle, std::string name) : handle_(std::move(handle)), name_(std::move(name)) {}
  static File open_checked(const std::filesystem::path& path, bool probe);
  Handle handle_;
  std::string name_;
};

/// Tells the HDF5 library not to shut itself down from an atexit handler (H5dont_atexit).
/// tailsim closes every handle itself and never leaves data for HDF5 to flush, so the
/// shutdown only ever met objects that HDF5's own error paths leaked while refusing a
/// damaged file, and then printed "infinite loop closing library" or crashed at exit.
/// Call once, before any other use of this layer (the command line's entry point does).
void disable_library_close_at_exit();

/// Creates a new HDF5 file at `target` atomically: `write` fills the root group of an
/// in-memory file, whose sealed image is written, synced and published as `mode` says.
/// If `write` throws or the disk is full nothing appears at `target`. `write` must not keep
/// objects beyond its return.
void write_file(const std::filesystem::path& target, Publish mode,
                const std::function<void(const Group& root)>& write);

/// The bytes of the HDF5 file whose bytes are `file` (sealed or not; named `name` in
/// messages) after `change` has modified its root group in memory, sealed: how a publisher
/// completes a copy of a candidate without writing through the HDF5 library.
std::string updated_image(const std::string& name, const std::string& file,
                          const std::function<void(const Group& root)>& change);

}  // namespace tailsim::hdf5
