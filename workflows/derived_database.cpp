#include "workflows/derived_database.h"

#include <algorithm>
#include <optional>

#include "core/hdf5_file.h"
#include "database_builder/registry.h"
#include "database_builder/registry_path.h"
#include "database_builder/semantic_version.h"
#include "database_builder/sha256.h"
#include "synthetic/builtin_reference.h"

namespace tailsim::workflows {
namespace {

namespace fs = std::filesystem;
namespace db = database_builder;

}  // namespace

ParentDatabase load_parent_database(std::string_view spec, const fs::path& registry) {
  if (const std::optional<std::string> builtin = synthetic::builtin_reference_spec(spec)) {
    AeroDatabase d = synthetic::builtin_reference(*builtin);
    std::vector<db::LineageStep> chain =
        *builtin == "reference" ? db::reference_lineage()
                                : db::reference_lineage(*builtin, d.identity().description);
    return {std::move(d), {"", "", *builtin + " (built-in)"}, std::move(chain), {}};
  }
  const fs::path file = db::parse_semantic_version(spec)
                            ? db::Registry(registry).resolve(spec)
                            : db::check_database_file(fs::path{std::string(spec)});
  ParentDatabase p{read_aero_database(file), {}, db::read_lineage(file), {}};
  p.derived_from.sha256 = p.chain.front().sha256;  // read_lineage hashed the file
  p.derived_from.file = file.filename().string();
  {
    const hdf5::File h = hdf5::File::open(file);
    if (h.root().has_attribute("release_version"))
      p.derived_from.version = h.root().read_string_attribute("release_version");
    p.provenance = db::read_provenance(h.root());
  }
  return p;
}

AeroDatabase with_identity(const AeroDatabase& d, DatabaseIdentity identity) {
  return AeroDatabase(std::move(identity), d.wing(), d.tail_geometry(), d.wing_body(),
                      d.tail(IceState::clean), d.tail(IceState::iced), d.downwash(), d.lateral(),
                      d.envelope(), d.mass_properties());
}

void write_derived_database(const fs::path& path, const AeroDatabase& database,
                            const ParentDatabase& parent, db::LineageStep step,
                            const ProvenanceAttributes& added) {
  ProvenanceAttributes provenance;
  for (const auto& inherited : parent.provenance) {
    const std::string& key = inherited.first;
    const auto mine =
        std::find_if(added.begin(), added.end(), [&key](const auto& a) { return a.first == key; });
    provenance.emplace_back(key, mine == added.end() ? inherited.second : mine->second);
  }
  for (const auto& a : added)
    if (std::none_of(provenance.begin(), provenance.end(),
                     [&a](const auto& p) { return p.first == a.first; }))
      provenance.push_back(a);
  step.derived_from = parent.derived_from;
  write_aero_database(path, database, Publish::replace, provenance, [&](const hdf5::Group& root) {
    db::write_lineage(root, step, parent.chain);
  });
}

}  // namespace tailsim::workflows
