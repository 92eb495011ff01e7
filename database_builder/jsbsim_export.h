#pragma once
/// JSBSim <aerodynamics> XML equivalent to the simulator's build-up (simulator/
/// aero_buildup.h), with tailsim's lagged downwash as a JSBSim <system>;
/// docs/jsbsim-export.md says what is exact and what is left out (trim bias, reversible
/// elevator, extrapolation, ...).
///
/// Every database table becomes one named function aero/tailsim/<group>/<table> (e.g.
/// aero/tailsim/tail/iced/CL_t) holding a JSBSim <table> with the database's own SI
/// breakpoints and values (printed with 17 significant digits, so they read back bit for
/// bit). Axes with a single breakpoint are dropped (the table is constant along them); a
/// table of more than three varying axes is written as a sum over its last axis of 1-D
/// "hat" tables times 3-D slices, which is the same multilinear interpolation. Forces use
/// JSBSim's body axes X, Y, Z (x forward, z down, as the database) and the moments ROLL,
/// PITCH, YAW about the aerodynamic reference point, which must be the database's cg.
/// Dimensional factors are in JSBSim's units: qbar in psf (aero/qbar-psf), S in ft^2,
/// b and cbar in ft, so forces come out in lbf and moments in ft lbf. Thrust is not in the
/// axes: CT is the input property aero/tailsim/thrust-coefficient (no propulsion property
/// is read), and the complete aircraft (jsbsim_aircraft.h) applies T = CT qbar S itself.

#include <filesystem>
#include <string>
#include <string_view>

#include "core/aero_database.h"

namespace tailsim::database_builder {

struct JsbsimExportLabel {
  std::string version;  ///< release version or file the database came from
  std::string sha256;   ///< of that file
};

/// Where the inputs aero/tailsim/ice and aero/tailsim/thrust-coefficient are declared:
/// in the <aerodynamics> (value 0, for a file to include in an aircraft of one's own), or
/// elsewhere (the complete aircraft declares them with its trim values).
enum class JsbsimInputs { declared_here, declared_elsewhere };

/// The <aerodynamics> element with its header comment (no XML declaration).
std::string jsbsim_aerodynamics_element(const AeroDatabase& db, const JsbsimExportLabel& label,
                                        JsbsimInputs inputs);

/// The XML document (UTF-8, ends with a newline) of the <aerodynamics> element with the
/// inputs declared in it. Deterministic: same input, same bytes.
std::string jsbsim_aerodynamics_xml(const AeroDatabase& db, const JsbsimExportLabel& label);

/// The <system> "tailsim-downwash-lag" (with its comment, no XML declaration) holding the
/// state aero/tailsim/downwash/epsilon-lagged-rad the aerodynamics' tail reads:
/// simulator/downwash_lag.h's equation, integrated once per JSBSim frame (the comment in
/// the file and docs/jsbsim-export.md give the evaluation order).
std::string jsbsim_downwash_lag_element(const AeroDatabase& db);

/// The same as a system file (XML declaration, then the element).
std::string jsbsim_downwash_lag_xml(const AeroDatabase& db);

/// The system file written beside an aerodynamics file: <stem>-downwash-lag.xml.
std::filesystem::path jsbsim_downwash_lag_path(const std::filesystem::path& aerodynamics_file);

/// Writes jsbsim_downwash_lag_xml at jsbsim_downwash_lag_path(out), then
/// jsbsim_aerodynamics_xml at `out`, each atomically (replacing existing files).
void write_jsbsim_aerodynamics(const std::filesystem::path& out, const AeroDatabase& db,
                               const JsbsimExportLabel& label);

/// `text` made fit for an XML comment ("--" may not appear in one: "- " instead).
std::string jsbsim_comment_text(std::string_view text);

/// The JSBSim property an axis of the database is looked up by (InputError for an axis
/// name the export does not know).
std::string jsbsim_property_for_axis(const std::string& axis_name);

}  // namespace tailsim::database_builder
