#pragma once
/// The aerodynamic database: the data the database builder produces and the simulator
/// reads (seed §3.4, reference-facts §5). The tailplane is kept apart from the rest of the
/// aircraft so that it can be iced on its own: wing-body tables hold the flight-test totals
/// minus the tail's part, tail tables hold the tail's own 3-D coefficients against its
/// local angle of attack, and downwash and the tail dynamic-pressure ratio join the two.
///
/// Everything is SI with angles in radians, body axes (x forward, z down). Every table has
/// a fixed name, value unit and axis list (names, units, order); the constructor checks
/// them all and throws InputError naming the table and the broken rule. The HDF5 layout,
/// schema "tailsim-aero-database" version 1.0, and every table's meaning are in
/// docs/aero-database.md. Writing is atomic; reading refuses another major version.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/atomic_file.h"
#include "core/gridded_table.h"
#include "core/ice_state.h"
#include "core/mass_properties.h"
#include "core/table_envelope.h"

namespace tailsim {

namespace hdf5 {
class Group;
}

inline constexpr std::string_view kAeroDatabaseSchema = "tailsim-aero-database";
inline constexpr std::string_view kAeroDatabaseVersion = "1.0";

/// reference: a model made from public numbers, not flight-test truth; candidate: built
/// by the workbench, not yet validated; published: validated and released.
enum class DatabaseKind { reference, candidate, published };
std::string_view to_string(DatabaseKind kind);
std::optional<DatabaseKind> parse_database_kind(std::string_view text);

struct DatabaseIdentity {
  std::string name;
  std::string description;
  DatabaseKind kind = DatabaseKind::candidate;
  std::string source_notes;  ///< where the numbers come from
};

/// The point the moment coefficients are about, in the aircraft's structural axes: fuselage
/// station (m, aft positive) and waterline (m, up positive), on the plane of symmetry.
struct MomentReference {
  double station = 0.0;
  double waterline = 0.0;
};

/// Reference geometry of the coefficients: S (m^2), b (m), mean aerodynamic chord (m), and
/// the moment reference point when known (a database estimated from flight data holds the
/// mean c.g. of its maneuvers; without one, moments are about an unstated c.g. and a replay
/// takes the record's c.g. for it).
struct WingGeometry {
  double area = 0.0;
  double span = 0.0;
  double chord = 0.0;
  std::optional<MomentReference> moment_reference;
};

struct TailGeometry {
  double area = 0.0;                 ///< S_t, m^2 (0 allowed: no tail)
  double span = 0.0;                 ///< b_t, m
  double chord = 0.0;                ///< c_t, reference chord of Cm_t, m
  double arm = 0.0;                  ///< l_t, cg to tail aerodynamic centre along -x body, m
  double incidence = 0.0;            ///< i_t, rad, leading edge up positive
  double elevator_area = 0.0;        ///< S_e, reference area of Ch, m^2
  double elevator_chord = 0.0;       ///< c_e, reference chord of Ch, m
  double downwash_lag_length = 0.0;  ///< wing-to-tail distance of the downwash delay, m
};

/// Wing-body (total minus tail), body axes. Axes (alpha, flap, thrust_coefficient) except
/// the rate derivatives, (alpha, flap). cm0_trim_bias is used by trim only (seed §3.4).
struct WingBodyTables {
  GriddedTable cx;             ///< "CX_wb", 1 (thrust itself excluded)
  GriddedTable cz;             ///< "CZ_wb", 1
  GriddedTable cm;             ///< "Cm_wb", 1, about the cg
  GriddedTable cz_q;           ///< "CZq_wb", 1/rad, per qhat = q cbar / 2V
  GriddedTable cm_q;           ///< "Cmq_wb", 1/rad
  GriddedTable cm0_trim_bias;  ///< "Cm0_trim_bias", 1
};

/// One ice state of the tail: 3-D coefficients over (alpha_tail, elevator), on S_t, and
/// the dynamic-pressure ratio over (flap, thrust_coefficient).
struct TailTables {
  GriddedTable lift;             ///< "CL_t", 1, down-loading negative
  GriddedTable drag;             ///< "CD_t", 1
  GriddedTable pitching_moment;  ///< "Cm_t", 1, about the tail a.c., on S_t c_t
  GriddedTable hinge_moment;     ///< "Ch_t", 1, on S_e c_e, trailing edge down positive
  GriddedTable eta;              ///< "eta_t_clean" / "eta_t_iced", 1
};

/// Over (alpha, flap, thrust_coefficient, airspeed).
struct DownwashTables {
  GriddedTable epsilon;          ///< "epsilon", rad
  GriddedTable depsilon_dalpha;  ///< "depsilon_dalpha", 1
};

/// Lateral-directional derivatives over (alpha, flap), 1/rad, on phat = p b/2V,
/// rhat = r b/2V, beta, aileron and rudder. Names "CY_beta", "Cl_p", "Cn_dr", ...
struct LateralTables {
  GriddedTable cy_beta, cy_p, cy_r, cy_aileron, cy_rudder;
  GriddedTable cl_beta, cl_p, cl_r, cl_aileron, cl_rudder;
  GriddedTable cn_beta, cn_p, cn_r, cn_aileron, cn_rudder;
};

/// Which tables lie on one grid (TableGrid ==), so that a lookup may locate its query once
/// for all of them (GridPoint, core/gridded_table.h) and still give each table's own value
/// bit for bit. Found by the AeroDatabase constructor.
struct SharedGrids {
  bool wing_body = false;          ///< CX_wb, CZ_wb, Cm_wb
  bool wing_body_rates = false;    ///< CZq_wb, Cmq_wb
  bool lateral = false;            ///< the 15 lateral tables
  bool rates_and_lateral = false;  ///< all of the 17 above together (CZq_wb's grid)
  bool tail_clean = false;         ///< CL_t, CD_t, Cm_t, Ch_t of the clean tail
  bool tail_iced = false;          ///< the same of the iced tail
  bool downwash = false;           ///< epsilon, depsilon_dalpha
  /// eta_t of the tail has one value and its axes are the wing-body grid's, queried with
  /// the same coordinates just before: its value is that one value, its checks already made.
  bool eta_held_clean = false;
  bool eta_held_iced = false;

  bool tail(IceState ice) const noexcept { return ice == IceState::clean ? tail_clean : tail_iced; }
  bool eta_held(IceState ice) const noexcept {
    return ice == IceState::clean ? eta_held_clean : eta_held_iced;
  }
};

class AeroDatabase {
 public:
  /// Throws InputError (channel = the table's path, e.g. "/tail/iced/CL_t") when a table
  /// has another name, value unit or axis list than the schema's, or when a geometry
  /// value is not finite, a length not positive, or an area negative; when `envelope`
  /// names a table the schema has not or does not fit its table (check_envelope); or when
  /// the mass properties (optional: nothing = not recorded) fail check_mass_properties.
  AeroDatabase(DatabaseIdentity identity, WingGeometry wing, TailGeometry tail,
               WingBodyTables wing_body, TailTables tail_clean, TailTables tail_iced,
               DownwashTables downwash, LateralTables lateral, DatabaseEnvelope envelope = {},
               std::optional<AircraftMassProperties> mass_properties = std::nullopt);

  const DatabaseIdentity& identity() const noexcept { return identity_; }
  const WingGeometry& wing() const noexcept { return wing_; }
  const TailGeometry& tail_geometry() const noexcept { return tail_; }
  const WingBodyTables& wing_body() const noexcept { return wing_body_; }
  const TailTables& tail(IceState ice) const noexcept {
    return ice == IceState::clean ? tail_clean_ : tail_iced_;
  }
  const DownwashTables& downwash() const noexcept { return downwash_; }
  const LateralTables& lateral() const noexcept { return lateral_; }
  const SharedGrids& shared_grids() const noexcept { return shared_; }
  /// The tables' validity envelopes (table_envelope.h); empty: none recorded.
  const DatabaseEnvelope& envelope() const noexcept { return envelope_; }
  /// The mass properties the file records (group /mass_properties); nothing if it does not.
  const std::optional<AircraftMassProperties>& mass_properties() const noexcept {
    return mass_properties_;
  }

 private:
  DatabaseIdentity identity_;
  WingGeometry wing_;
  TailGeometry tail_;
  WingBodyTables wing_body_;
  TailTables tail_clean_;
  TailTables tail_iced_;
  DownwashTables downwash_;
  LateralTables lateral_;
  SharedGrids shared_;
  DatabaseEnvelope envelope_;
  std::optional<AircraftMassProperties> mass_properties_;
};

/// Every table of the database with its path ("/wing_body/CX_wb", ...), in file order.
std::vector<std::pair<std::string, const GriddedTable*>> database_tables(const AeroDatabase& db);

/// Writes the database as one HDF5 file, published atomically as `mode` says.
void write_aero_database(const std::filesystem::path& path, const AeroDatabase& database,
                         Publish mode);

/// Where a database came from: (name, value) string attributes of the group /provenance
/// (input file hashes, build options; docs/aero-database.md lists the names the builder
/// writes). Readers of schema 1.0 ignore the group.
using ProvenanceAttributes = std::vector<std::pair<std::string, std::string>>;

/// As above, with a /provenance group holding `provenance` (in the given order).
void write_aero_database(const std::filesystem::path& path, const AeroDatabase& database,
                         Publish mode, const ProvenanceAttributes& provenance);

/// As above; `extra` then adds its own groups and attributes to the root group of the file
/// being written (lineage, acceptance record: database_builder/lineage.h), in the same
/// atomic write. Readers of schema 1.0 ignore groups they do not know.
void write_aero_database(const std::filesystem::path& path, const AeroDatabase& database,
                         Publish mode, const ProvenanceAttributes& provenance,
                         const std::function<void(const hdf5::Group& root)>& extra);

/// Reads and validates a database file. InputError naming the file and object for a
/// missing or malformed part, another schema, or a major version other than 1.
AeroDatabase read_aero_database(const std::filesystem::path& path);

}  // namespace tailsim
