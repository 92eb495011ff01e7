#pragma once
/// The tables' validity envelopes (core/table_envelope.h) as `db show` and `db diff` print
/// them: JSON in SI (rad), text in degrees, a table without one "not recorded".

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "core/aero_database.h"

namespace tailsim::cli {

/// {"recorded": false} or {"recorded": true, "source", "covered": [{"variable", "unit",
/// "min", "max"}], "axes": [{"name", "unit", "status": [per breakpoint]}]}.
nlohmann::json envelope_json(const TableEnvelope* envelope, const GriddedTable& table);

/// The db show lines of one table's envelope (indented, newline-terminated).
std::string envelope_text(const TableEnvelope* envelope, const GriddedTable& table);

/// The envelope_json / envelope_text of the database's table at `path` ("not recorded"
/// also for a path that is not one of the schema's tables).
nlohmann::json table_envelope_json(const AeroDatabase& db, const std::string& path);
std::string table_envelope_text(const AeroDatabase& db, const std::string& path);

/// db show's top-level "envelope": {"recorded": any table has one, "tables": {path:
/// envelope_json}}.
nlohmann::json database_envelope_json(const AeroDatabase& db);

/// Per table path, what differs between the envelopes of a and b (tables whose envelopes
/// are equal are left out).
std::vector<std::pair<std::string, std::string>> envelope_differences(const AeroDatabase& a,
                                                                      const AeroDatabase& b);

/// A value of `unit` as shown to the user: degrees for "rad", else as it is; the unit shown.
std::pair<double, std::string> shown(double value, const std::string& unit);

}  // namespace tailsim::cli
