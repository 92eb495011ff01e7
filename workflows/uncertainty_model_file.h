#pragma once
/// Where an uncertainty model (uncertainty_model.h) lives (docs/risk.md "Storing a model"):
///  * a TOML model file, written by hand (format in docs/risk.md): [inputs] name =
///    { distribution = "normal"|"uniform", spread = x } (an input not listed has no
///    uncertainty), and [[correlation]] inputs = ["a", "b"], value = r (unlisted pairs 0);
///  * the group /uncertainty of a database HDF5 file (schema "tailsim-uncertainty" 1.0):
///    string attributes schema, version, source; attribute inputs (names, model order),
///    distributions (names), spreads (doubles, each in its input's unit, units in
///    attribute units), correlation (n x n doubles, row-major). Written into a candidate
///    before `db publish`, it is published with the version and covered by its SHA-256;
///    readers of the database schema 1.0 ignore the group, so the layout stays compatible.

#include <filesystem>
#include <optional>
#include <string>

#include "workflows/uncertainty_model.h"

namespace tailsim::hdf5 {
class Group;
}

namespace tailsim::workflows {

inline constexpr std::string_view kUncertaintySchema = "tailsim-uncertainty";
inline constexpr std::string_view kUncertaintyVersion = "1.0";

/// InputError naming the file, line and key for a syntax error, an unknown input or key,
/// a spread outside its range, a correlation outside [-1, 1] or of an input with itself,
/// or a matrix that is not positive definite.
UncertaintyModel read_uncertainty_toml(const std::filesystem::path& file);

void write_uncertainty_group(const hdf5::Group& root, const UncertaintyModel& model,
                             const std::string& source);
/// The model of /uncertainty, nothing when the file has none. InputError naming the file
/// for another schema or major version, an unknown input or malformed attributes.
std::optional<UncertaintyModel> read_uncertainty_group(const hdf5::Group& root);

/// The model a database file records (nothing without /uncertainty).
std::optional<UncertaintyModel> read_uncertainty_model(const std::filesystem::path& database);

/// Writes `model` into the candidate database at `candidate` (atomically, sealed anew).
/// InputError for a file inside a registry or a published one (published files never
/// change), or one that already records a model.
void write_uncertainty_into_candidate(const std::filesystem::path& candidate,
                                      const UncertaintyModel& model, const std::string& source);

}  // namespace tailsim::workflows
