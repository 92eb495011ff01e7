#include "app/db_commands.h"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/db_export_command.h"
#include "app/db_uncertainty_command.h"
#include "app/envelope_json.h"
#include "app/exit_code.h"
#include "app/lineage_show.h"
#include "app/mass_properties_json.h"
#include "core/aero_database.h"
#include "core/hdf5_file.h"
#include "core/input_error.h"
#include "core/table_hdf5.h"
#include "database_builder/published_database.h"
#include "database_builder/registry.h"
#include "database_builder/registry_gc.h"
#include "database_builder/registry_path.h"
#include "database_builder/semantic_version.h"
#include "database_builder/table_diff.h"
#include "synthetic/builtin_reference.h"
#include "tailsim_version.h"

namespace tailsim::cli {
namespace {

namespace fs = std::filesystem;
namespace db = database_builder;
using nlohmann::json;

constexpr const char* kDefaultRegistry = "tables";
constexpr const char* kRegistryHelp = "Registry folder (default ./tables)";

struct DbOptions {
  std::string registry = kDefaultRegistry;
  std::string candidate;
  std::string version;
  std::string notes;
  std::string a, b;
  bool json = false;
  bool unaccepted = false;
};

/// A registry version X.Y.Z or a .h5 path (checked against its index if it lies in a
/// registry); hash checked either way.
fs::path resolve(const db::Registry& registry, const std::string& spec) {
  return db::resolve_database_spec(spec, registry.folder());
}

int run_publish(const DbOptions& o) {
  db::ReleaseRequest request;
  request.version = db::require_semantic_version(o.version);
  request.notes = o.notes;
  request.tailsim_version = TAILSIM_VERSION_STRING;
  request.tailsim_git_hash = TAILSIM_GIT_HASH;
  request.unaccepted = o.unaccepted;
  const db::Registry registry(o.registry);
  const bool fresh = !registry.exists();
  const db::IndexEntry e = registry.publish(o.candidate, request);
  fmt::print("{} {} {}\n", e.version, e.sha256, (registry.folder() / e.file).string());
  if (fresh) std::fprintf(stderr, "created the registry folder %s\n", o.registry.c_str());
  std::fprintf(stderr, "published %s into %s\n", e.version.c_str(), o.registry.c_str());
  return kSuccess;
}

int run_list(const DbOptions& o) {
  const db::Registry registry(o.registry);
  registry.require_folder();  // a mistyped --registry must not look like an empty one
  const std::vector<db::IndexEntry> entries = registry.list();
  if (o.json) {
    json versions = json::array();
    for (const db::IndexEntry& e : entries)
      versions.push_back({{"version", e.version},
                          {"sha256", e.sha256},
                          {"created", e.created},
                          {"accepted", release_accepted_of(fs::path(o.registry) / e.file)}});
    std::puts(json{{"versions", versions}}.dump(2).c_str());
  } else {
    for (const db::IndexEntry& e : entries)
      fmt::print("{:<12} {}  {}\n", e.version, e.created, e.sha256);
    if (entries.empty()) std::fprintf(stderr, "no published versions in %s\n", o.registry.c_str());
  }
  return kSuccess;
}

int run_verify(const DbOptions& o) {
  const db::VerifyReport r = db::Registry(o.registry).verify();
  std::size_t bad = 0;
  for (const db::VersionCheck& c : r.versions) bad += c.status != "ok";
  if (o.json) {
    json versions = json::array();
    for (const db::VersionCheck& c : r.versions)
      versions.push_back({{"version", c.entry.version},
                          {"file", c.entry.file},
                          {"status", c.status},
                          {"sha256", c.entry.sha256},
                          {"actual_sha256", c.actual_sha256},
                          {"detail", c.detail}});
    std::puts(json{{"ok", r.ok()},
                   {"versions", versions},
                   {"unindexed", r.unindexed},
                   {"stale_temporaries", r.stale_temporaries}}
                  .dump(2)
                  .c_str());
  } else {
    for (const db::VersionCheck& c : r.versions)
      fmt::print("{:<12} {}{}\n", c.entry.version, c.status,
                 c.detail.empty() ? std::string() : ": " + c.detail);
    for (const std::string& f : r.unindexed)
      fmt::print("{:<12} unindexed (whole; the next publish adds it to the index)\n", f);
    for (const std::string& f : r.stale_temporaries)
      fmt::print(
          "{:<12} temporary of a publisher (stale unless one is running: 'tailsim db gc' "
          "removes it)\n",
          f);
  }
  if (!r.ok()) {
    std::fprintf(stderr, "tailsim: error: %zu of %zu published version(s) failed verification\n",
                 bad, r.versions.size());
    return kBadInput;
  }
  return kSuccess;
}

json table_json(const hdf5::Group& root, const std::string& path) {
  const hdf5::Dataset ds = root.open_dataset(path.substr(1));
  const std::size_t slash = path.rfind('/');
  const std::string parent = path.substr(1, slash == 0 ? 0 : slash - 1);
  const GriddedTable t = parent.empty()
                             ? read_table(root, path.substr(slash + 1))
                             : read_table(root.open_group(parent), path.substr(slash + 1));
  json axes = json::array();
  for (std::size_t i = 0; i < t.grid().rank(); ++i) {
    const Axis& a = t.grid().axis(i);
    json axis = {{"name", a.name},
                 {"unit", a.unit},
                 {"breakpoints", a.breakpoints.size()},
                 {"min", a.breakpoints.front()},
                 {"max", a.breakpoints.back()},
                 {"out_of_range", to_string(a.out_of_range)}};
    const std::string key = "valid_range_" + std::to_string(i);
    if (ds.has_attribute(key)) axis["valid_range"] = ds.read_doubles_attribute(key);
    axes.push_back(std::move(axis));
  }
  return {{"path", path}, {"unit", t.unit()}, {"description", t.description()}, {"axes", axes}};
}

int run_show(const DbOptions& o) {
  const fs::path file = resolve(db::Registry(o.registry), o.version);
  const AeroDatabase database = read_aero_database(file);
  const hdf5::File h = hdf5::File::open(file);
  const hdf5::Group root = h.root();
  json attributes = json::object();
  for (const std::string& name : root.attribute_names()) {
    // Decoded by the first reader that accepts the attribute's type and shape.
    try {
      attributes[name] = root.read_string_attribute(name);
    } catch (const InputError&) {
      try {
        attributes[name] = root.read_double_attribute(name);
      } catch (const InputError&) {
        try {
          attributes[name] = root.read_doubles_attribute(name);
        } catch (const InputError&) {
          try {
            attributes[name] = root.read_int_attribute(name);
          } catch (const InputError&) {
            attributes[name] = nullptr;  // another type: listed, not decoded
          }
        }
      }
    }
  }
  json tables = json::array();
  for (const std::string& path : db::table_paths(file)) {
    tables.push_back(table_json(root, path));
    tables.back()["envelope"] = table_envelope_json(database, path);
  }
  if (o.json) {
    json j{{"file", file.string()},
           {"attributes", attributes},
           {"mass_properties", mass_properties_json(database.mass_properties())},
           {"tables", tables},
           {"envelope", database_envelope_json(database)}};
    j.update(history_json(file));
    std::puts(j.dump(2).c_str());
    return kSuccess;
  }
  fmt::print("{}\n", file.string());
  for (const auto& [key, value] : attributes.items())
    fmt::print("  {:<26} {}\n", key, value.is_string() ? value.get<std::string>() : value.dump());
  fmt::print("{}", mass_properties_text(database.mass_properties()));
  fmt::print("tables (axis [unit] breakpoints min..max, valid range, out-of-range):\n");
  for (const json& t : tables) {
    fmt::print("  {} [{}]\n", t["path"].get<std::string>(), t["unit"].get<std::string>());
    for (const json& a : t["axes"])
      fmt::print("      {} [{}] {} {:.6g}..{:.6g}{} {}\n", a["name"].get<std::string>(),
                 a["unit"].get<std::string>(), a["breakpoints"].get<std::size_t>(),
                 a["min"].get<double>(), a["max"].get<double>(),
                 a.contains("valid_range")
                     ? fmt::format(", valid {:.6g}..{:.6g}", a["valid_range"][0].get<double>(),
                                   a["valid_range"][1].get<double>())
                     : std::string(),
                 a["out_of_range"].get<std::string>());
    fmt::print("{}", table_envelope_text(database, t["path"].get<std::string>()));
  }
  print_history(file);
  return kSuccess;
}

int run_log(const DbOptions& o) {
  print_log(resolve(db::Registry(o.registry), o.version), o.json);
  return kSuccess;
}

int run_diff(const DbOptions& o) {
  const db::Registry registry(o.registry);
  const fs::path a = resolve(registry, o.a), b = resolve(registry, o.b);
  const std::vector<db::TableDifference> diffs = db::diff_database_files(a, b);
  const auto envelopes = envelope_differences(read_aero_database(a), read_aero_database(b));
  const auto envelope_of = [&envelopes](const std::string& path) {
    for (const auto& [p, what] : envelopes)
      if (p == path) return what;
    return std::string();
  };
  if (o.json) {
    json tables = json::array();
    for (const db::TableDifference& d : diffs) {
      json t = {{"path", d.path}, {"status", to_string(d.status)}, {"unit", d.unit}};
      if (d.status == db::DiffStatus::compared) {
        json where = json::array();
        for (const db::AxisCoordinate& c : d.where)
          where.push_back({{"axis", c.axis}, {"unit", c.unit}, {"value", c.value}});
        t.update({{"max_abs", d.max_abs},
                  {"rms", d.rms},
                  {"points", d.points},
                  {"resampled", d.resampled},
                  {"where", where},
                  {"value_a", d.value_a},
                  {"value_b", d.value_b}});
      } else if (!d.detail.empty()) {
        t["detail"] = d.detail;
      }
      t["envelope_difference"] = envelope_of(d.path);
      tables.push_back(std::move(t));
    }
    std::puts(json{{"a", a.string()}, {"b", b.string()}, {"tables", tables}}.dump(2).c_str());
    return kSuccess;
  }
  fmt::print("A = {}\nB = {}\n{:<28} {:>12} {:>12}  where (A's breakpoints)\n", a.string(),
             b.string(), "table", "max |B-A|", "RMS");
  for (const db::TableDifference& d : diffs) {
    if (d.status != db::DiffStatus::compared) {
      fmt::print("{:<28} {}\n", d.path, to_string(d.status));
      continue;
    }
    std::string where;
    for (const db::AxisCoordinate& c : d.where)
      where += fmt::format("{}{}={:.6g} {}", where.empty() ? "" : ", ", c.axis, c.value, c.unit);
    fmt::print("{:<28} {:>12.4g} {:>12.4g}  {}{}\n", d.path, d.max_abs, d.rms,
               d.max_abs > 0.0 ? where : std::string("-"), d.resampled ? " (B resampled)" : "");
  }
  for (const auto& [path, what] : envelopes)
    fmt::print("{:<28} envelope differs: {}\n", path, what);
  return kSuccess;
}

int run_gc(const DbOptions& o) {
  const db::GcReport r = db::collect_garbage(db::Registry(o.registry));
  if (o.json) {
    std::puts(json{{"removed", r.removed}, {"kept", r.kept}}.dump(2).c_str());
  } else {
    for (const std::string& f : r.removed)
      fmt::print("removed {}\n", (fs::path(o.registry) / f).string());
    for (const std::string& f : r.kept)
      fmt::print("kept {} (not a regular file; tailsim did not write it)\n",
                 (fs::path(o.registry) / f).string());
  }
  std::fprintf(stderr, "removed %zu stale temporar%s from %s\n", r.removed.size(),
               r.removed.size() == 1 ? "y" : "ies", o.registry.c_str());
  return kSuccess;
}

}  // namespace

void add_registry_option(CLI::App& command, std::string& registry) {
  command.add_option("--registry", registry,
                     "Registry of published versions, for a --db given as X.Y.Z (default "
                     "./tables)");
}

void add_database_options(CLI::App& command, std::string& db, std::string& registry,
                          const std::string& what) {
  std::string builtin;
  for (const std::string& spec : synthetic::builtin_reference_specs())
    builtin.append(builtin.empty() ? "" : ", ").append(spec);
  command
      .add_option("--db", db,
                  what + ": " + builtin +
                      " (built-in), a published X.Y.Z (see --registry) or a database .h5 file")
      ->required();
  add_registry_option(command, registry);
}

void add_db_commands(CLI::App& app, int& result) {
  auto* group = app.add_subcommand("db", "Published database versions: publish, list, check");
  group->require_subcommand(1);
  const auto o = std::make_shared<DbOptions>();
  const auto registry_option = [&o](CLI::App* c) {
    c->add_option("--registry", o->registry, kRegistryHelp);
  };

  auto* publish = group->add_subcommand("publish", "Publish a candidate as an immutable version");
  publish->add_option("CANDIDATE", o->candidate, "Candidate database (.h5) from tailsim build")
      ->required();
  publish->add_option("--version", o->version, "Semantic version X.Y.Z")->required();
  publish->add_option("--notes", o->notes, "Release notes stored in the file");
  publish->add_flag("--unaccepted", o->unaccepted,
                    "Publish a candidate without a passing acceptance record of its tables "
                    "(stored in the file: release_accepted = no)");
  registry_option(publish);
  publish->callback([o, &result] { result = run_publish(*o); });

  auto* list = group->add_subcommand("list", "List the published versions");
  registry_option(list);
  list->add_flag("--json", o->json, "Write one JSON document to stdout");
  list->callback([o, &result] { result = run_list(*o); });

  auto* verify = group->add_subcommand("verify", "Re-hash and re-read every published version");
  registry_option(verify);
  verify->add_flag("--json", o->json, "Write one JSON document to stdout");
  verify->callback([o, &result] { result = run_verify(*o); });

  auto* show = group->add_subcommand("show", "Print a version's metadata and tables");
  show->add_option("VERSION", o->version, "X.Y.Z in the registry, or a database .h5")->required();
  registry_option(show);
  show->add_flag("--json", o->json, "Write one JSON document to stdout");
  show->callback([o, &result] { result = run_show(*o); });

  auto* log = group->add_subcommand("log", "Print a version's lineage, newest step first");
  log->add_option("VERSION", o->version, "X.Y.Z in the registry, or a database .h5")->required();
  registry_option(log);
  log->add_flag("--json", o->json, "Write one JSON document to stdout");
  log->callback([o, &result] { result = run_log(*o); });

  auto* diff = group->add_subcommand("diff", "Per-table max and RMS change from A to B");
  diff->add_option("A", o->a, "X.Y.Z in the registry, or a database .h5")->required();
  diff->add_option("B", o->b, "X.Y.Z in the registry, or a database .h5")->required();
  registry_option(diff);
  diff->add_flag("--json", o->json, "Write one JSON document to stdout");
  diff->callback([o, &result] { result = run_diff(*o); });

  auto* gc = group->add_subcommand(
      "gc", "Remove the temporaries interrupted publishers left (never a published file)");
  registry_option(gc);
  gc->add_flag("--json", o->json, "Write one JSON document to stdout");
  gc->callback([o, &result] { result = run_gc(*o); });

  add_db_export_command(*group, result);
  add_db_uncertainty_command(*group, result);
}

}  // namespace tailsim::cli
