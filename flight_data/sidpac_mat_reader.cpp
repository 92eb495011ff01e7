#include "flight_data/sidpac_mat_reader.h"

#include <matio.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/input_error.h"
#include "flight_data/channel_vocabulary.h"
#include "flight_data/location.h"
#include "flight_data/maneuver_metadata.h"
#include "flight_data/mat_v5_structure.h"
#include "flight_data/number_text.h"

namespace tailsim::flight_data {
namespace {

// SIDPAC fdata columns (1-based) as labelled in fds.varlab/varunits; names as in the NASA
// CSV export where it has the column, else spelled after SIDPAC's label.
struct SidpacColumn {
  std::size_t column;
  std::string_view name;
  std::string_view unit;
};
constexpr auto kLayout = std::to_array<SidpacColumn>({
    {1, "time", "s"},
    {2, "V", "ft/s"},
    {3, "beta", "deg"},
    {4, "alpha", "deg"},
    {5, "p", "deg/s"},
    {6, "q", "deg/s"},
    {7, "r", "deg/s"},
    {8, "phi", "deg"},
    {9, "theta", "deg"},
    {10, "psi", "deg"},
    {11, "ax", "g"},
    {12, "ay", "g"},
    {13, "az", "g"},
    {14, "elevator", "deg"},
    {15, "aileron", "deg"},
    {16, "rudder", "deg"},
    {17, "te_flap", "deg"},
    {18, "le_flap", "deg"},
    {27, "qbar", "lbf/ft2"},
    {28, "mach", "1"},
    {29, "rho", "slug/ft3"},
    {30, "alt", "ft"},
    {31, "lon_stick", "in"},
    {32, "lat_stick", "in"},
    {33, "rudder_pedal", "in"},
    {34, "throttle", "deg"},
    {38, "thrust", "lbf"},
    {39, "thrust2", "lbf"},
    {40, "thrust3", "lbf"},
    {41, "thrust4", "lbf"},
    {42, "pdot", "deg/s2"},
    {43, "qdot", "deg/s2"},
    {44, "rdot", "deg/s2"},
    {45, "xcg", "in"},
    {46, "ycg", "in"},
    {47, "zcg", "in"},
    {48, "mass", "slug"},
    {49, "Ixx", "slug-ft2"},
    {50, "Iyy", "slug-ft2"},
    {51, "Izz", "slug-ft2"},
    {52, "Ixz", "slug-ft2"},
    {53, "ax_meas", "g"},
    {54, "ay_meas", "g"},
    {55, "az_meas", "g"},
    {56, "alphadot", "deg/s"},
    {57, "betadot", "deg/s"},
    {58, "roll_tv", "deg"},
    {59, "pitch_tv", "deg"},
    {60, "yaw_tv", "deg"},
    {61, "CX", "1"},
    {62, "CY", "1"},
    {63, "CZ", "1"},
    {64, "Cl", "1"},
    {65, "Cm", "1"},
    {66, "Cn", "1"},
    {67, "CD", "1"},
    {68, "CYw", "1"},
    {69, "CL", "1"},
    {70, "CT", "1"},
    {71, "phat", "1"},
    {72, "qhat", "1"},
    {73, "rhat", "1"},
    {74, "u", "ft/s"},
    {75, "v", "ft/s"},
    {76, "w", "ft/s"},
    {77, "S", "ft2"},
    {78, "b", "ft"},
    {79, "cbar", "ft"},
});
constexpr std::size_t kLayoutColumns = 90;

struct MatCloser {
  void operator()(mat_t* m) const { Mat_Close(m); }
};
struct VarFreer {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};

std::size_t element_count(const matvar_t& v) {
  std::size_t n = 1;
  for (int k = 0; k < v.rank; ++k) n *= v.dims[k];
  return n;
}

bool is_real_double_matrix(const matvar_t& v) {
  return v.class_type == MAT_C_DOUBLE && v.isComplex == 0 && v.rank == 2 &&
         (v.data != nullptr || element_count(v) == 0);
}

void append_utf8(std::string& out, unsigned code) {
  if (code < 0x80) {
    out += static_cast<char>(code);
  } else if (code < 0x800) {
    out += static_cast<char>(0xC0 | (code >> 6));
    out += static_cast<char>(0x80 | (code & 0x3F));
  } else {
    out += static_cast<char>(0xE0 | (code >> 12));
    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  }
}

// A char array as text (rows joined by a space), a real scalar in its shortest exact
// decimal form (the NASA files store some maneuver numbers as doubles), else "".
std::string field_text(const matvar_t* v) {
  if (v == nullptr || v->rank != 2 || v->data == nullptr || element_count(*v) == 0) return "";
  if (v->class_type == MAT_C_CHAR && (v->data_size == 1 || v->data_size == 2)) {
    const std::size_t rows = v->dims[0], cols = v->dims[1];
    std::string text;
    for (std::size_t r = 0; r < rows; ++r) {
      std::string row;
      for (std::size_t c = 0; c < cols; ++c) {
        const std::size_t i = c * rows + r;  // MATLAB is column-major
        append_utf8(row, v->data_size == 1 ? static_cast<const unsigned char*>(v->data)[i]
                                           : static_cast<const std::uint16_t*>(v->data)[i]);
      }
      const std::string_view trimmed = trim(row);
      if (trimmed.empty()) continue;
      if (!text.empty()) text += ' ';
      text += trimmed;
    }
    return text;
  }
  if (v->class_type == MAT_C_DOUBLE && v->isComplex == 0 && element_count(*v) == 1) {
    std::array<char, 32> buffer{};
    const double x = *static_cast<const double*>(v->data);
    return std::string(buffer.data(), std::to_chars(buffer.begin(), buffer.end(), x).ptr);
  }
  return "";
}

// After matio's read: every value the file declares for `name` (rows x cols doubles, as
// the structural check found them) is in memory. A shortfall here is a matio failure the
// structural check did not foresee; it must never become a shortened channel.
void check_complete(const matvar_t& v, const MatV5Structure& structure, const std::string& name,
                    std::size_t rows, std::size_t cols, const std::string& file) {
  const auto declared = std::find_if(structure.variables.begin(), structure.variables.end(),
                                     [&](const MatV5Variable& d) { return d.name == name; });
  const bool as_declared = declared != structure.variables.end() &&
                           declared->dims == std::vector<std::uint64_t>{v.dims[0], v.dims[1]};
  if (!as_declared || v.rank != 2 || v.dims[0] != rows || v.dims[1] != cols ||
      v.data_size != sizeof(double) || v.nbytes != rows * cols * sizeof(double) ||
      (rows * cols != 0 && v.data == nullptr)) {
    throw InputError(in_file(file, name),
                     "matio read " + name + " incompletely (expected " + std::to_string(rows) +
                         " x " + std::to_string(cols) + " doubles)",
                     "save the file again from MATLAB (save -v7 or -v6) and read that copy");
  }
}

std::vector<MetadataEntry> fds_entries(mat_t* mat, const std::string& file) {
  std::vector<MetadataEntry> entries;
  const std::unique_ptr<matvar_t, VarFreer> fds(Mat_VarRead(mat, "fds"));
  if (!fds || fds->class_type != MAT_C_STRUCT || element_count(*fds) == 0) return entries;
  const unsigned n = Mat_VarGetNumberOfFields(fds.get());
  char* const* names = Mat_VarGetStructFieldnames(fds.get());
  for (unsigned k = 0; k < n; ++k) {
    const std::string key = names[k];
    const std::string value = field_text(Mat_VarGetStructFieldByIndex(fds.get(), k, 0));
    if (key == "t" || key == "fdata" || value.empty()) continue;
    entries.push_back({key, value, in_file(file, "fds." + key)});
  }
  return entries;
}

}  // namespace

Maneuver read_sidpac_mat(const std::filesystem::path& path, const CheckOptions& options) {
  const std::string file = path.string();
  if (!std::filesystem::is_regular_file(path)) {
    throw InputError(in_file(file), "no such file", "check the path");
  }
  // matio trusts the element sizes it finds; check the whole structure first.
  const MatV5Structure structure = check_mat_v5_structure(path);
  const std::unique_ptr<mat_t, MatCloser> mat(Mat_Open(file.c_str(), MAT_ACC_RDONLY));
  if (!mat) {
    throw InputError(in_file(file), "not a MATLAB .mat file",
                     "give a MATLAB level-5 .mat file holding SIDPAC's t and fdata");
  }
  const std::unique_ptr<matvar_t, VarFreer> fdata(Mat_VarRead(mat.get(), "fdata"));
  if (!fdata || !is_real_double_matrix(*fdata)) {
    throw InputError(in_file(file, "fdata"),
                     fdata ? "fdata is not a real double matrix" : "no variable 'fdata'",
                     "save SIDPAC's data matrix as fdata, N samples x 90 columns of double");
  }
  const std::size_t rows = fdata->dims[0], cols = fdata->dims[1];
  if (cols > kLayoutColumns) {
    throw InputError(in_file(file, "fdata"),
                     "fdata has " + std::to_string(cols) + " columns; the SIDPAC layout has " +
                         std::to_string(kLayoutColumns),
                     "save fdata in SIDPAC's 90-column layout");
  }
  const std::unique_ptr<matvar_t, VarFreer> t(Mat_VarRead(mat.get(), "t"));
  if (!t || !is_real_double_matrix(*t) || element_count(*t) != rows) {
    throw InputError(
        in_file(file, "t"),
        !t ? "no variable 't'"
           : "t is not a real vector of " + std::to_string(rows) + " doubles (one per fdata row)",
        "save the time from the start of the record (s) as t, N x 1");
  }
  check_complete(*fdata, structure, "fdata", rows, cols, file);
  check_complete(*t, structure, "t", t->dims[0], t->dims[1], file);

  std::vector<Channel> channels;
  const auto* time = static_cast<const double*>(t->data);
  channels.push_back(
      {"t", channel_unit("t", "s", in_file(file, "t")), std::vector<double>(time, time + rows)});
  const auto* data = static_cast<const double*>(fdata->data);
  for (std::size_t col = 0; col < cols; ++col) {
    const double* first = data + col * rows;  // column-major
    if (std::all_of(first, first + rows, [](double x) { return x == 0.0; })) continue;
    const auto layout = std::find_if(kLayout.begin(), kLayout.end(),
                                     [&](const SidpacColumn& c) { return c.column == col + 1; });
    const bool known = layout != kLayout.end();
    std::string name = known ? std::string(layout->name) : "fdata" + std::to_string(col + 1);
    units::Unit unit = channel_unit(name, known ? layout->unit : "1", in_file(file, name));
    Channel channel{std::move(name), unit, {}};
    channel.si.reserve(rows);
    for (const double* x = first; x != first + rows; ++x) channel.si.push_back(unit.to_si(*x));
    channels.push_back(std::move(channel));
  }

  const std::vector<MetadataEntry> entries = fds_entries(mat.get(), file);
  Metadata metadata = make_metadata(path, entries, channels);
  Maneuver maneuver(std::move(metadata), std::move(channels));
  check_maneuver(maneuver, options, SampleOrigin{file, {}});
  return maneuver;
}

}  // namespace tailsim::flight_data
