#include "core/hdf5_file.h"

#include <fcntl.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <functional>
#include <numeric>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "core/hdf5_probe.h"
#include "core/hdf5_seal.h"

namespace tailsim::hdf5 {

static_assert(std::is_same_v<hid_t, Handle::Id>, "HDF5 >= 1.10 uses 64-bit identifiers");
static_assert(std::is_same_v<herr_t, int>);

namespace {

namespace fs = std::filesystem;

// Silences HDF5's automatic error-stack printing for one call and restores the previous
// handler afterwards; failures are reported through InputError instead.
class QuietErrors {
 public:
  QuietErrors() {
    H5Eget_auto2(H5E_DEFAULT, &handler_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, handler_, data_); }
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;

 private:
  H5E_auto2_t handler_ = nullptr;
  void* data_ = nullptr;
};

// The innermost message on HDF5's error stack (the most specific one), then clears it.
std::string hdf5_reason() {
  std::string reason;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_DOWNWARD,
      [](unsigned, const H5E_error2_t* e, void* out) -> herr_t {
        if (e->desc != nullptr) *static_cast<std::string*>(out) = e->desc;
        return 0;
      },
      &reason);
  H5Eclear2(H5E_DEFAULT);
  return reason.empty() ? std::string() : " (HDF5: " + reason + ")";
}

InputError located(const std::string& file, const std::string& path, std::string problem,
                   std::string fix) {
  InputLocation where;
  where.file = file;
  where.channel = path;
  return InputError(std::move(where), std::move(problem), std::move(fix));
}

[[noreturn]] void fail(const std::string& file, const std::string& path, std::string problem,
                       std::string fix) {
  throw located(file, path, std::move(problem), std::move(fix));
}

const char* const kCheckFile = "check that the file is a complete tailsim HDF5 file";
const char* const kCheckWrite = "check the free disk space and that object names are unique";

Handle checked(hid_t id, Handle::Closer close, const Object& at, const std::string& what,
               const char* fix = kCheckFile) {
  if (id < 0) throw at.error(what + hdf5_reason(), fix);
  return Handle(id, close);
}

void check(herr_t status, const Object& at, const std::string& what, const char* fix = kCheckFile) {
  if (status < 0) throw at.error(what + hdf5_reason(), fix);
}

std::string join(const std::string& parent, std::string_view name) {
  return (parent == "/" ? parent : parent + "/") + std::string(name);
}

Handle utf8_string_type() {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  return Handle(type, H5Tclose);
}

Handle simple_space(const Object& at, std::span<const hsize_t> dims) {
  const hid_t space = dims.empty()
                          ? H5Screate(H5S_SCALAR)
                          : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  return checked(space, H5Sclose, at, "cannot create a dataspace");
}

void write_attribute(const Object& at, std::string_view name, hid_t file_type, hid_t mem_type,
                     std::span<const hsize_t> dims, const void* data) {
  const std::string key(name);
  const Handle space = simple_space(at, dims);
  const Handle attr =
      checked(H5Acreate2(at.id(), key.c_str(), file_type, space.id(), H5P_DEFAULT, H5P_DEFAULT),
              H5Aclose, at, "cannot create attribute '" + key + "'", kCheckWrite);
  const bool empty = !dims.empty() && dims.front() == 0;
  if (!empty)
    check(H5Awrite(attr.id(), mem_type, data), at, "cannot write attribute '" + key + "'",
          kCheckWrite);
}

// An open attribute with its type class and element count, checked for shape.
struct OpenAttribute {
  Handle attr;
  Handle type;
  Handle space;
  std::size_t count = 0;
};

OpenAttribute open_attribute(const Object& at, std::string_view name, H5T_class_t want,
                             const char* want_text, bool scalar) {
  const std::string key(name);
  if (H5Aexists(at.id(), key.c_str()) <= 0)
    throw at.error("missing attribute '" + key + "'", kCheckFile);
  OpenAttribute a;
  a.attr = checked(H5Aopen(at.id(), key.c_str(), H5P_DEFAULT), H5Aclose, at,
                   "cannot open attribute '" + key + "'");
  a.type = checked(H5Aget_type(a.attr.id()), H5Tclose, at, "cannot read the type of '" + key + "'");
  a.space =
      checked(H5Aget_space(a.attr.id()), H5Sclose, at, "cannot read the shape of '" + key + "'");
  if (H5Tget_class(a.type.id()) != want)
    throw at.error("attribute '" + key + "' is not " + want_text, kCheckFile);
  const int rank = H5Sget_simple_extent_ndims(a.space.id());
  const hssize_t count = H5Sget_simple_extent_npoints(a.space.id());
  if (rank < 0 || rank > 1 || count < 0 || (scalar && count != 1))
    throw at.error("attribute '" + key + "' has the wrong shape (expected " +
                       (scalar ? "one value" : "a 1-D array") + ")",
                   kCheckFile);
  if (static_cast<std::size_t>(count) > kMaxAttributeValues)
    throw at.error("attribute '" + key + "' declares " + std::to_string(count) +
                       " values, more than the " + std::to_string(kMaxAttributeValues) +
                       " an attribute may hold",
                   kCheckFile);
  a.count = static_cast<std::size_t>(count);
  return a;
}

std::vector<std::string> read_string_values(const Object& at, std::string_view name) {
  const OpenAttribute a = open_attribute(at, name, H5T_STRING, "a string", false);
  const std::string what = "cannot read attribute '" + std::string(name) + "'";
  std::vector<std::string> out;
  out.reserve(a.count);
  if (H5Tis_variable_str(a.type.id()) > 0) {
    // Same character set in memory as in the file, so HDF5 converts nothing.
    const Handle mem = utf8_string_type();
    H5Tset_cset(mem.id(), H5Tget_cset(a.type.id()));
    std::vector<char*> buffer(a.count, nullptr);
    check(H5Aread(a.attr.id(), mem.id(), buffer.data()), at, what);
    for (const char* s : buffer) out.emplace_back(s != nullptr ? s : "");
    H5Dvlen_reclaim(mem.id(), a.space.id(), H5P_DEFAULT, buffer.data());
  } else {
    const std::size_t size = H5Tget_size(a.type.id());
    if (size == 0 || size > (std::size_t{1} << 16))
      throw at.error("attribute '" + std::string(name) + "' has strings of " +
                         std::to_string(size) + " bytes (at most 65536)",
                     kCheckFile);
    const Handle mem(H5Tcopy(a.type.id()), H5Tclose);
    std::vector<char> buffer(a.count * size);
    check(H5Aread(a.attr.id(), mem.id(), buffer.data()), at, what);
    const bool space_padded = H5Tget_strpad(a.type.id()) == H5T_STR_SPACEPAD;
    for (std::size_t i = 0; i < a.count; ++i) {
      std::string s(buffer.data() + i * size, size);
      s.resize(space_padded ? s.find_last_not_of(' ') + 1 : std::min(s.find('\0'), size));
      out.push_back(std::move(s));
    }
  }
  return out;
}

template <class T>
std::vector<T> read_numbers(const Object& at, std::string_view name, H5T_class_t want,
                            const char* want_text, hid_t mem_type, bool scalar) {
  const OpenAttribute a = open_attribute(at, name, want, want_text, scalar);
  std::vector<T> out(a.count);
  if (!out.empty())
    check(H5Aread(a.attr.id(), mem_type, out.data()), at,
          "cannot read attribute '" + std::string(name) + "'");
  return out;
}

// Refuses a dataset whose declared size cannot be real before its buffer is allocated:
// unfiltered values are stored in the file, so they cannot outnumber its bytes.
void check_fits_in_file(const Object& dataset, std::size_t count, std::size_t value_size) {
  if (count > kMaxValues)
    throw dataset.error("dataset declares " + std::to_string(count) + " values, more than the " +
                            std::to_string(kMaxValues) + " tailsim reads",
                        kCheckFile);
  const Handle dcpl = checked(H5Dget_create_plist(dataset.id()), H5Pclose, dataset,
                              "cannot read the storage properties");
  if (H5Pget_nfilters(dcpl.id()) > 0) return;  // compressed: bounded by kMaxValues only
  const Handle file = checked(H5Iget_file_id(dataset.id()), H5Fclose, dataset, "H5Iget_file_id");
  hsize_t file_size = 0;
  check(H5Fget_filesize(file.id(), &file_size), dataset, "cannot read the file size");
  if (value_size == 0 || count > file_size / value_size)
    throw dataset.error("dataset declares " + std::to_string(count) + " values of " +
                            std::to_string(value_size) + " bytes, more than the file's " +
                            std::to_string(file_size) + " bytes hold",
                        kCheckFile);
}

// Writes all of `bytes` to `path` (an existing empty temporary file); errno becomes the
// message (ENOSPC, EFBIG, EDQUOT...).
void write_image(const fs::path& path, const std::string& target, const std::string& bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  if (fd < 0)
    fail(target, "", std::string("cannot write the file: ") + std::strerror(errno), kCheckWrite);
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : EIO;
      ::close(fd);
      fail(target, "",
           std::string("cannot write the file: ") + std::strerror(err) + " after " +
               std::to_string(done) + " of " + std::to_string(bytes.size()) + " bytes",
           "free disk space (or raise the file size limit) and run the command again");
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0)
    fail(target, "", std::string("cannot write the file: ") + std::strerror(errno), kCheckWrite);
}

// A file access property list for an in-memory file (HDF5's core driver, no backing store).
Handle memory_access(const std::string& name) {
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  if (fapl.id() < 0 || H5Pset_fapl_core(fapl.id(), std::size_t{1} << 20, 0) < 0)
    fail(name, "", "cannot set up an in-memory HDF5 file" + hdf5_reason(), "");
  return fapl;
}

// The name an in-memory file has inside HDF5: never a path on disk, so HDF5 does not take
// it for a file it already has open (it compares names for files without a backing store).
std::string memory_name(const std::string& name) { return "tailsim-memory:" + name; }

// The bytes of an open in-memory file, after flushing it, with its seal.
std::string sealed_image(hid_t file, const std::string& name) {
  if (H5Fflush(file, H5F_SCOPE_GLOBAL) < 0)
    fail(name, "", "cannot complete the HDF5 file" + hdf5_reason(), "");
  const ssize_t size = H5Fget_file_image(file, nullptr, 0);
  if (size <= 0) fail(name, "", "cannot read back the HDF5 image" + hdf5_reason(), "");
  std::string image(static_cast<std::size_t>(size), '\0');
  if (H5Fget_file_image(file, image.data(), image.size()) != size)
    fail(name, "", "cannot read back the HDF5 image" + hdf5_reason(), "");
  return sealed_file(image);
}

}  // namespace

Handle::Handle(Handle&& other) noexcept
    : id_(std::exchange(other.id_, -1)), close_(std::exchange(other.close_, nullptr)) {}

Handle& Handle::operator=(Handle&& other) noexcept {
  if (this != &other) {
    Handle old(std::move(*this));
    id_ = std::exchange(other.id_, -1);
    close_ = std::exchange(other.close_, nullptr);
  }
  return *this;
}

Handle::~Handle() {
  if (id_ >= 0 && close_ != nullptr) {
    const QuietErrors quiet;
    close_(id_);
  }
}

InputError Object::error(std::string problem, std::string fix) const {
  return located(file_, path_, std::move(problem), std::move(fix));
}

bool Object::has_attribute(std::string_view name) const {
  const QuietErrors quiet;
  return H5Aexists(id(), std::string(name).c_str()) > 0;
}

std::vector<std::string> Object::attribute_names() const {
  const QuietErrors quiet;
  std::vector<std::string> names;
  hsize_t index = 0;
  check(H5Aiterate2(
            id(), H5_INDEX_NAME, H5_ITER_INC, &index,
            [](hid_t, const char* name, const H5A_info_t*, void* out) -> herr_t {
              static_cast<std::vector<std::string>*>(out)->emplace_back(name);
              return 0;
            },
            &names),
        *this, "cannot list the attributes");
  return names;
}

void Object::remove_attribute(std::string_view name) const {
  const QuietErrors quiet;
  const std::string key(name);
  if (H5Aexists(id(), key.c_str()) <= 0) throw error("missing attribute '" + key + "'", kCheckFile);
  check(H5Adelete(id(), key.c_str()), *this, "cannot delete attribute '" + key + "'", kCheckWrite);
}

void Object::write_string_attribute(std::string_view name, std::string_view value) const {
  const QuietErrors quiet;
  const std::string text(value);
  const char* data = text.c_str();
  const Handle type = utf8_string_type();
  write_attribute(*this, name, type.id(), type.id(), {}, &data);
}

void Object::write_strings_attribute(std::string_view name,
                                     std::span<const std::string> values) const {
  const QuietErrors quiet;
  std::vector<const char*> data;
  data.reserve(values.size());
  for (const std::string& v : values) data.push_back(v.c_str());
  const hsize_t dims[] = {values.size()};
  const Handle type = utf8_string_type();
  write_attribute(*this, name, type.id(), type.id(), dims, data.data());
}

void Object::write_double_attribute(std::string_view name, double value) const {
  const QuietErrors quiet;
  write_attribute(*this, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {}, &value);
}

void Object::write_doubles_attribute(std::string_view name, std::span<const double> values) const {
  const QuietErrors quiet;
  const hsize_t dims[] = {values.size()};
  write_attribute(*this, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, dims, values.data());
}

void Object::write_int_attribute(std::string_view name, std::int64_t value) const {
  const QuietErrors quiet;
  write_attribute(*this, name, H5T_STD_I64LE, H5T_NATIVE_INT64, {}, &value);
}

std::string Object::read_string_attribute(std::string_view name) const {
  const QuietErrors quiet;
  std::vector<std::string> values = read_string_values(*this, name);
  if (values.size() != 1)
    throw error("attribute '" + std::string(name) + "' holds " + std::to_string(values.size()) +
                    " strings, expected one",
                kCheckFile);
  return std::move(values.front());
}

std::vector<std::string> Object::read_strings_attribute(std::string_view name) const {
  const QuietErrors quiet;
  return read_string_values(*this, name);
}

double Object::read_double_attribute(std::string_view name) const {
  const QuietErrors quiet;
  return read_numbers<double>(*this, name, H5T_FLOAT, "floating point", H5T_NATIVE_DOUBLE, true)
      .front();
}

std::vector<double> Object::read_doubles_attribute(std::string_view name) const {
  const QuietErrors quiet;
  return read_numbers<double>(*this, name, H5T_FLOAT, "floating point", H5T_NATIVE_DOUBLE, false);
}

std::int64_t Object::read_int_attribute(std::string_view name) const {
  const QuietErrors quiet;
  return read_numbers<std::int64_t>(*this, name, H5T_INTEGER, "an integer", H5T_NATIVE_INT64, true)
      .front();
}

std::vector<std::size_t> Dataset::dims() const {
  const QuietErrors quiet;
  const Handle space = checked(H5Dget_space(id()), H5Sclose, *this, "cannot read the shape");
  const int rank = H5Sget_simple_extent_ndims(space.id());
  if (rank < 0) throw error("cannot read the rank" + hdf5_reason(), kCheckFile);
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space.id(), dims.data(), nullptr);
  return {dims.begin(), dims.end()};
}

std::vector<double> Dataset::read() const {
  const QuietErrors quiet;
  const Handle type = checked(H5Dget_type(id()), H5Tclose, *this, "cannot read the type");
  if (H5Tget_class(type.id()) != H5T_FLOAT)
    throw error("dataset is not floating point", kCheckFile);
  const Handle space = checked(H5Dget_space(id()), H5Sclose, *this, "cannot read the shape");
  const hssize_t count = H5Sget_simple_extent_npoints(space.id());
  if (count < 0) throw error("cannot read the size" + hdf5_reason(), kCheckFile);
  check_fits_in_file(*this, static_cast<std::size_t>(count), H5Tget_size(type.id()));
  std::vector<double> values(static_cast<std::size_t>(count));
  if (!values.empty())
    check(H5Dread(id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), *this,
          "cannot read the values");
  return values;
}

Group Group::create_group(std::string_view path) const {
  const QuietErrors quiet;
  const std::string full = join(this->path(), path);
  if (exists(path))
    throw error("cannot create group '" + full + "': it already exists", kCheckWrite);
  const Handle lcpl = checked(H5Pcreate(H5P_LINK_CREATE), H5Pclose, *this, "H5Pcreate");
  H5Pset_create_intermediate_group(lcpl.id(), 1);
  return Group(
      checked(H5Gcreate2(id(), std::string(path).c_str(), lcpl.id(), H5P_DEFAULT, H5P_DEFAULT),
              H5Gclose, *this, "cannot create group '" + full + "'", kCheckWrite),
      file(), full);
}

Group Group::open_group(std::string_view path) const {
  const QuietErrors quiet;
  const std::string full = join(this->path(), path);
  if (!is_group(path))
    throw error("no group '" + full + "'" + (exists(path) ? " (it is not a group)" : ""),
                kCheckFile);
  return Group(checked(H5Gopen2(id(), std::string(path).c_str(), H5P_DEFAULT), H5Gclose, *this,
                       "cannot open group '" + full + "'"),
               file(), full);
}

Dataset Group::open_dataset(std::string_view path) const {
  const QuietErrors quiet;
  const std::string full = join(this->path(), path);
  if (!exists(path)) throw error("no dataset '" + full + "'", kCheckFile);
  return Dataset(checked(H5Dopen2(id(), std::string(path).c_str(), H5P_DEFAULT), H5Dclose, *this,
                         "cannot open dataset '" + full + "'"),
                 file(), full);
}

bool Group::exists(std::string_view path) const {
  const QuietErrors quiet;
  if (path.empty()) return false;
  // H5Lexists fails rather than answers when an intermediate group is missing, so each
  // prefix "a", "a/b", ... is checked in turn.
  for (std::size_t slash = path.find('/');; slash = path.find('/', slash + 1)) {
    if (H5Lexists(id(), std::string(path.substr(0, slash)).c_str(), H5P_DEFAULT) <= 0) return false;
    if (slash == std::string_view::npos) break;
  }
  // A soft link can exist while its target does not.
  return H5Oexists_by_name(id(), std::string(path).c_str(), H5P_DEFAULT) > 0;
}

bool Group::is_group(std::string_view path) const {
  const QuietErrors quiet;
  if (!exists(path)) return false;
  const Handle object(H5Oopen(id(), std::string(path).c_str(), H5P_DEFAULT), H5Oclose);
  return object.id() >= 0 && H5Iget_type(object.id()) == H5I_GROUP;
}

std::vector<std::string> Group::children() const {
  const QuietErrors quiet;
  H5G_info_t info;
  check(H5Gget_info(id(), &info), *this, "cannot list the group");
  std::vector<std::string> names;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t size =
        H5Lget_name_by_idx(id(), ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (size < 0) throw error("cannot list the group" + hdf5_reason(), kCheckFile);
    std::string name(static_cast<std::size_t>(size) + 1, '\0');
    H5Lget_name_by_idx(id(), ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size(),
                       H5P_DEFAULT);
    name.resize(static_cast<std::size_t>(size));
    names.push_back(std::move(name));
  }
  return names;
}

Dataset Group::write_dataset(std::string_view name, std::span<const std::size_t> dims,
                             std::span<const double> values) const {
  const QuietErrors quiet;
  const std::string full = join(path(), name);
  const std::size_t count =
      std::accumulate(dims.begin(), dims.end(), std::size_t{1}, std::multiplies<>());
  if (count != values.size())
    throw std::invalid_argument("write_dataset " + full + ": shape holds " + std::to_string(count) +
                                " values, got " + std::to_string(values.size()));
  const std::vector<hsize_t> shape(dims.begin(), dims.end());
  const Handle space = simple_space(*this, shape);
  Dataset dataset(checked(H5Dcreate2(id(), std::string(name).c_str(), H5T_IEEE_F64LE, space.id(),
                                     H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                          H5Dclose, *this, "cannot create dataset '" + full + "'", kCheckWrite),
                  file(), full);
  if (!values.empty())
    check(H5Dwrite(dataset.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
          dataset, "cannot write the values", kCheckWrite);
  return dataset;
}

Dataset Group::write_array(std::string_view name, std::span<const double> values) const {
  const std::size_t dims[] = {values.size()};
  return write_dataset(name, dims, values);
}

std::vector<double> Group::read_array(std::string_view name) const {
  const Dataset dataset = open_dataset(name);
  if (dataset.dims().size() != 1)
    throw dataset.error(
        "expected a 1-D dataset, found rank " + std::to_string(dataset.dims().size()), kCheckFile);
  return dataset.read();
}

File File::open(const fs::path& path) { return open_checked(path, true); }
File File::open_unprobed(const fs::path& path) { return open_checked(path, false); }

File File::open_checked(const fs::path& path, bool probe) {
  const QuietErrors quiet;
  const std::string name = path.string();
  std::error_code ignored;
  if (!fs::exists(path, ignored)) fail(name, "", "file not found", "check the path");
  if (!fs::is_regular_file(path, ignored))
    fail(name, "", "not a regular file (a directory, device or pipe)",
         "give the path of a tailsim HDF5 file");
  if (probe && check_seal(path) == Seal::absent) probe_in_child(path);
  if (H5Fis_hdf5(name.c_str()) <= 0)
    fail(name, "", "not an HDF5 file" + hdf5_reason(), "give the path of a tailsim HDF5 file");
  const hid_t id = H5Fopen(name.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id < 0) fail(name, "", "cannot open the HDF5 file" + hdf5_reason(), kCheckFile);
  return File(Handle(id, H5Fclose), name);
}

Group File::root() const {
  const QuietErrors quiet;
  const hid_t id = H5Gopen2(handle_.id(), "/", H5P_DEFAULT);
  if (id < 0) fail(name_, "/", "cannot open the root group" + hdf5_reason(), kCheckFile);
  return Group(Handle(id, H5Gclose), name_, "/");
}

void disable_library_close_at_exit() { H5dont_atexit(); }

void write_file(const fs::path& target, Publish mode,
                const std::function<void(const Group& root)>& write) {
  const std::string name = target.string();
  std::string image;
  {
    const QuietErrors quiet;
    const Handle fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
    if (fcpl.id() < 0 || H5Pset_userblock(fcpl.id(), kSealBlockSize) < 0)
      fail(name, "", "cannot reserve the seal block" + hdf5_reason(), "");
    const Handle fapl = memory_access(name);
    const hid_t id = H5Fcreate(memory_name(name).c_str(), H5F_ACC_TRUNC, fcpl.id(), fapl.id());
    if (id < 0) fail(name, "", "cannot create the HDF5 file" + hdf5_reason(), "");
    const Handle file(id, H5Fclose);
    {
      const hid_t root = H5Gopen2(id, "/", H5P_DEFAULT);
      if (root < 0) fail(name, "/", "cannot open the root group" + hdf5_reason(), "");
      write(Group(Handle(root, H5Gclose), name, "/"));
    }
    image = sealed_image(id, name);
  }
  write_file_atomically(target, mode,
                        [&](const fs::path& temp) { write_image(temp, name, image); });
}

std::string updated_image(const std::string& name, const std::string& file,
                          const std::function<void(const Group& root)>& change) {
  const QuietErrors quiet;
  const std::string_view hdf5 = hdf5_image(file);
  if (hdf5.empty()) fail(name, "", "not an HDF5 file", "give the path of a tailsim HDF5 file");
  const Handle fapl = memory_access(name);
  // HDF5 copies the buffer (no H5LT callbacks): the caller's bytes are never modified.
  if (H5Pset_file_image(fapl.id(), const_cast<char*>(hdf5.data()), hdf5.size()) < 0)
    fail(name, "", "cannot load the HDF5 image" + hdf5_reason(), kCheckFile);
  const hid_t id = H5Fopen(memory_name(name).c_str(), H5F_ACC_RDWR, fapl.id());
  if (id < 0) fail(name, "", "cannot open the HDF5 image" + hdf5_reason(), kCheckFile);
  const Handle opened(id, H5Fclose);
  {
    const hid_t root = H5Gopen2(id, "/", H5P_DEFAULT);
    if (root < 0) fail(name, "/", "cannot open the root group" + hdf5_reason(), kCheckFile);
    change(Group(Handle(root, H5Gclose), name, "/"));
  }
  return sealed_image(id, name);
}

}  // namespace tailsim::hdf5
