#include "app/db_export_command.h"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "app/exit_code.h"
#include "core/aero_database.h"
#include "core/input_error.h"
#include "core/units.h"
#include "database_builder/csv_export.h"
#include "database_builder/jsbsim_aircraft.h"
#include "database_builder/jsbsim_export.h"
#include "database_builder/mat_export.h"
#include "database_builder/registry_path.h"
#include "database_builder/sha256.h"
#include "simulator/trim.h"

namespace tailsim::cli {
namespace {

namespace fs = std::filesystem;
namespace db = database_builder;

struct ExportOptions {
  std::string version;  ///< positional VERSION
  std::string csv, mat, jsbsim, jsbsim_aircraft, out;
  std::string registry = "tables";
  // The trim point of the aircraft's initialization file (--jsbsim-aircraft).
  double kcas = 100.0, alt_ft = 5000.0, flap_deg = 0.0, ct = 0.0, gamma_deg = 0.0;
  std::string ice = "clean";
  CLI::Option* ct_option = nullptr;
  bool force = false;
};

// tailsim's trim at the options' point, with the database's own mass properties.
db::JsbsimTrimPoint aircraft_trim(const AeroDatabase& database, const ExportOptions& o,
                                  const fs::path& file) {
  if (!database.mass_properties())
    throw InputError({.file = file.string(), .channel = "/mass_properties"},
                     "the database records no mass properties for the JSBSim mass_balance",
                     "build the database from a campaign with a [mass_properties] table "
                     "(docs/aero-database.md)");
  if (!(o.kcas > 0.0) || !std::isfinite(o.kcas))
    throw InputError({.channel = "--kcas"}, "the airspeed must be positive",
                     "give the calibrated airspeed in kt, e.g. --kcas 100");
  const AircraftMassProperties& m = *database.mass_properties();
  simulator::AircraftSetup setup;
  setup.flap = units::deg_to_rad(o.flap_deg);
  setup.ice = o.ice == "iced" ? IceState::iced : IceState::clean;
  setup.mass = {m.mass, m.ixx, m.iyy, m.izz, m.ixz};
  simulator::TrimRequest r;
  r.airspeed = o.kcas * units::kKnot;
  r.calibrated = true;
  r.altitude = o.alt_ft * units::kFoot;
  if (o.ct_option != nullptr && o.ct_option->count() > 0) r.thrust_coefficient = o.ct;
  r.flight_path_angle = units::deg_to_rad(o.gamma_deg);
  const simulator::TrimResult t = simulator::trim(database, setup, r);
  if (!t.trimmed())
    throw InputError({.file = file.string(), .channel = "--kcas"},
                     "no trim for the JSBSim initialization file: " + t.message,
                     "choose another --kcas, --alt-ft, --flap-deg, --ct or --gamma-deg");
  namespace rb = simulator::rigid_body;
  db::JsbsimTrimPoint p;
  p.altitude = t.body[rb::kAltitude];
  p.u = t.body[rb::kU];
  p.w = t.body[rb::kW];
  p.theta = t.body[rb::kTheta];
  p.elevator = t.elevator;
  p.thrust_coefficient = t.thrust_coefficient;
  p.flap = setup.flap;
  p.ice = setup.ice;
  p.description = fmt::format(
      "{:g} KCAS, {:g} ft, flaps {:g} deg, {} tail, CT {:.6f}, alpha {:.6f} deg, elevator "
      "{:.6f} deg",
      o.kcas, o.alt_ft, o.flap_deg, o.ice, t.thrust_coefficient, units::rad_to_deg(t.alpha),
      units::rad_to_deg(t.elevator));
  return p;
}

int run_export(const ExportOptions& o) {
  // The old form names the version with --jsbsim (or --jsbsim-aircraft) and the output
  // with --out.
  const bool old_form = o.version.empty();
  if (old_form && (o.jsbsim.empty() == o.jsbsim_aircraft.empty() || o.out.empty()))
    throw CLI::ValidationError("db export",
                               "give VERSION then one of --csv DIR, --mat FILE, --jsbsim FILE.xml, "
                               "--jsbsim-aircraft DIR");
  if (!old_form && !o.out.empty())
    throw CLI::ValidationError("db export",
                               "--out belongs to 'db export --jsbsim VERSION --out "
                               "FILE.xml'; with VERSION first, give --jsbsim FILE.xml");
  const int formats =
      !o.csv.empty() + !o.mat.empty() + !o.jsbsim.empty() + !o.jsbsim_aircraft.empty();
  if (formats != 1)
    throw CLI::ValidationError("db export",
                               "give exactly one of --csv DIR, --mat FILE, --jsbsim "
                               "FILE.xml, --jsbsim-aircraft DIR");
  if (o.force && o.jsbsim_aircraft.empty())
    throw CLI::ValidationError("db export", "--force goes with --jsbsim-aircraft DIR only");
  const std::string version = !old_form           ? o.version
                              : !o.jsbsim.empty() ? o.jsbsim
                                                  : o.jsbsim_aircraft;
  const fs::path out = old_form            ? o.out
                       : !o.csv.empty()    ? o.csv
                       : !o.mat.empty()    ? o.mat
                       : !o.jsbsim.empty() ? o.jsbsim
                                           : o.jsbsim_aircraft;
  db::refuse_output_in_registry(out);  // before any input is read
  const fs::path file = db::resolve_database_spec(version, o.registry);
  const std::string sha256 = db::sha256_file(file);
  if (!o.csv.empty()) {
    db::write_tables_csv(out, file, {version, sha256});
    std::fprintf(stderr, "wrote one CSV per table of %s into %s\n", version.c_str(),
                 out.string().c_str());
  } else if (!o.mat.empty()) {
    db::write_tables_mat(out, file, {version, sha256});
    std::fprintf(stderr, "wrote the tables of %s as MATLAB structs to %s\n", version.c_str(),
                 out.string().c_str());
  } else if (!o.jsbsim.empty()) {
    const AeroDatabase database = read_aero_database(file);
    db::write_jsbsim_aerodynamics(out, database, {version, sha256});
    std::fprintf(stderr, "wrote JSBSim aerodynamics of %s to %s and its downwash lag to %s\n",
                 version.c_str(), out.string().c_str(),
                 db::jsbsim_downwash_lag_path(out).string().c_str());
  } else {
    const AeroDatabase database = read_aero_database(file);
    const db::JsbsimTrimPoint trim = aircraft_trim(database, o, file);
    db::write_jsbsim_aircraft(
        out, database, {version, sha256}, trim,
        o.force ? db::ExistingAircraft::replace : db::ExistingAircraft::refuse);
    std::fprintf(stderr, "wrote the JSBSim aircraft of %s into %s (initialization reset00: %s)\n",
                 version.c_str(), out.string().c_str(), trim.description.c_str());
  }
  return kSuccess;
}

}  // namespace

void add_db_export_command(CLI::App& group, int& result) {
  const auto o = std::make_shared<ExportOptions>();
  auto* e = group.add_subcommand(
      "export",
      "Write a version's tables as CSV, MATLAB structs, JSBSim aerodynamics or a JSBSim aircraft");
  e->add_option("VERSION", o->version, "X.Y.Z in the registry, or a database .h5");
  e->add_option("--csv", o->csv, "New folder to write one CSV per table into");
  e->add_option("--mat", o->mat, "MAT-file (level 5) to write, one struct per table");
  e->add_option("--jsbsim", o->jsbsim,
                "JSBSim <aerodynamics> XML file to write (or, with --out, the VERSION)");
  e->add_option("--jsbsim-aircraft", o->jsbsim_aircraft,
                "New folder to write a complete JSBSim aircraft into (DIR/<DIR name>.xml, "
                "DIR/reset00.xml); or, with --out DIR, the VERSION");
  e->add_option("--kcas", o->kcas, "--jsbsim-aircraft: trim airspeed, kt CAS")
      ->capture_default_str();
  e->add_option("--alt-ft", o->alt_ft, "--jsbsim-aircraft: trim altitude (standard day), ft")
      ->capture_default_str();
  e->add_option("--flap-deg", o->flap_deg, "--jsbsim-aircraft: flap deflection, deg")
      ->capture_default_str();
  e->add_option("--ice", o->ice, "--jsbsim-aircraft: tail ice state")
      ->check(CLI::IsMember({"clean", "iced"}))
      ->capture_default_str();
  o->ct_option =
      e->add_option("--ct", o->ct, "--jsbsim-aircraft: thrust coefficient, fixed (gamma free)");
  e->add_option("--gamma-deg", o->gamma_deg,
                "--jsbsim-aircraft: flight-path angle, deg, fixed (CT free; default 0)")
      ->excludes(o->ct_option);
  e->add_flag("--force", o->force,
              "--jsbsim-aircraft: replace an earlier export in DIR (never another folder)");
  e->add_option("--out", o->out,
                "XML file or aircraft folder, in the forms 'db export --jsbsim VERSION --out "
                "FILE' and 'db export --jsbsim-aircraft VERSION --out DIR'");
  e->add_option("--registry", o->registry, "Registry folder (default ./tables)");
  e->callback([o, &result] { result = run_export(*o); });
}

}  // namespace tailsim::cli
