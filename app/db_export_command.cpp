#include "app/db_export_command.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "app/exit_code.h"
#include "core/aero_database.h"
#include "database_builder/csv_export.h"
#include "database_builder/jsbsim_export.h"
#include "database_builder/mat_export.h"
#include "database_builder/registry_path.h"
#include "database_builder/sha256.h"

namespace tailsim::cli {
namespace {

namespace fs = std::filesystem;
namespace db = database_builder;

struct ExportOptions {
  std::string version;  ///< positional VERSION
  std::string csv, mat, jsbsim, out;
  std::string registry = "tables";
};

int run_export(const ExportOptions& o) {
  // The old form names the version with --jsbsim and the file with --out.
  const bool old_form = o.version.empty();
  if (old_form && (o.jsbsim.empty() || o.out.empty()))
    throw CLI::ValidationError("db export",
                               "give VERSION then one of --csv DIR, --mat FILE, --jsbsim FILE.xml");
  if (!old_form && !o.out.empty())
    throw CLI::ValidationError("db export",
                               "--out belongs to 'db export --jsbsim VERSION --out "
                               "FILE.xml'; with VERSION first, give --jsbsim FILE.xml");
  const int formats = !o.csv.empty() + !o.mat.empty() + !o.jsbsim.empty();
  if (formats != 1)
    throw CLI::ValidationError("db export",
                               "give exactly one of --csv DIR, --mat FILE, --jsbsim "
                               "FILE.xml");
  const std::string version = old_form ? o.jsbsim : o.version;
  const fs::path out = old_form         ? o.out
                       : !o.csv.empty() ? o.csv
                       : !o.mat.empty() ? o.mat
                                        : o.jsbsim;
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
  } else {
    const AeroDatabase database = read_aero_database(file);
    db::write_jsbsim_aerodynamics(out, database, {version, sha256});
    std::fprintf(stderr, "wrote JSBSim aerodynamics of %s to %s\n", version.c_str(),
                 out.string().c_str());
  }
  return kSuccess;
}

}  // namespace

void add_db_export_command(CLI::App& group, int& result) {
  const auto o = std::make_shared<ExportOptions>();
  auto* e = group.add_subcommand(
      "export", "Write a version's tables as CSV, MATLAB structs or JSBSim aerodynamics");
  e->add_option("VERSION", o->version, "X.Y.Z in the registry, or a database .h5");
  e->add_option("--csv", o->csv, "New folder to write one CSV per table into");
  e->add_option("--mat", o->mat, "MAT-file (level 5) to write, one struct per table");
  e->add_option("--jsbsim", o->jsbsim,
                "JSBSim <aerodynamics> XML file to write (or, with --out, the VERSION)");
  e->add_option("--out", o->out, "XML file, in the form 'db export --jsbsim VERSION --out FILE'");
  e->add_option("--registry", o->registry, "Registry folder (default ./tables)");
  e->callback([o, &result] { result = run_export(*o); });
}

}  // namespace tailsim::cli
