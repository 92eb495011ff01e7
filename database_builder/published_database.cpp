#include "database_builder/published_database.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string_view>

#include "core/aero_database.h"
#include "core/atomic_file.h"
#include "core/hdf5_file.h"
#include "core/input_error.h"
#include "core/regular_file.h"
#include "database_builder/acceptance_record.h"
#include "database_builder/sha256.h"

namespace tailsim::database_builder {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kTableMarker = "tailsim_table_schema";

// The whole candidate, read once. Only a regular file is read, and only as many bytes as it
// had when opened: a FIFO or /dev/zero given as the candidate cannot hang the publisher.
std::string read_bytes(const fs::path& path) {
  const RegularFile file(path, "the candidate file",
                         "give the path of a database .h5 file written by 'tailsim build'");
  std::string bytes;
  bytes.reserve(static_cast<std::size_t>(file.size()));
  const RegularFile::Prefix p =
      file.read_prefix(file.size(), [&bytes](const unsigned char* data, std::size_t n) {
        bytes.append(reinterpret_cast<const char*>(data), n);
      });
  if (p.longer) {
    InputLocation where;
    where.file = path.string();
    throw InputError(std::move(where), "the candidate file grew while it was read",
                     "publish a finished candidate, not one still being written");
  }
  return bytes;
}

void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) {
    InputLocation where;
    where.file = path.string();
    throw InputError(std::move(where), "cannot write the published copy",
                     "check the free disk space of the registry folder");
  }
}

// Every table dataset below `group`, depth first, with its absolute path.
void collect_tables(const hdf5::Group& group, std::vector<std::string>& out) {
  for (const std::string& name : group.children()) {
    if (group.is_group(name)) {
      collect_tables(group.open_group(name), out);
    } else {
      const hdf5::Dataset ds = group.open_dataset(name);
      if (ds.has_attribute(kTableMarker)) out.push_back(ds.path());
    }
  }
}

std::string range_key(std::size_t axis) { return "valid_range_" + std::to_string(axis); }

// Checks a candidate's fitted ranges and fills in the missing ones from the breakpoints.
void complete_valid_ranges(const hdf5::Dataset& ds) {
  const std::vector<std::string> names = ds.read_strings_attribute("axis_names");
  std::vector<std::string> source;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string key = range_key(i);
    const std::vector<double> b = ds.read_doubles_attribute("breakpoints_" + std::to_string(i));
    if (ds.has_attribute(key)) {
      const std::vector<double> r = ds.read_doubles_attribute(key);
      if (r.size() != 2 || !std::isfinite(r[0]) || !std::isfinite(r[1]) || r[0] > r[1] ||
          r[0] < b.front() || r[1] > b.back())
        throw ds.error("attribute '" + key + "' (fitted range of axis '" + names[i] +
                           "') is not [min, max] with min <= max inside the breakpoints",
                       "write valid_range_<i> as two finite numbers in the axis unit");
      source.emplace_back("candidate");
    } else {
      const double span[] = {b.front(), b.back()};
      ds.write_doubles_attribute(key, span);
      source.emplace_back("breakpoints");
    }
  }
  ds.write_strings_attribute("valid_range_source", source);
}

// The candidate's image with the release metadata added (in memory, sealed anew).
std::string completed(const fs::path& temp, const std::string& candidate,
                      const ReleaseRequest& request, const PublishedFile& meta,
                      const std::string& candidate_name, const std::string& accepted) {
  return hdf5::updated_image(temp.string(), candidate, [&](const hdf5::Group& root) {
    if (root.has_attribute("release_version"))
      throw root.error("the candidate already carries release metadata",
                       "publish the candidate written by 'tailsim build', not a published file");
    root.remove_attribute("kind");
    root.write_string_attribute("kind", to_string(DatabaseKind::published));
    root.write_string_attribute("release_version", meta.version);
    root.write_string_attribute("release_created_utc", meta.created_utc);
    root.write_string_attribute("release_tailsim_version", request.tailsim_version);
    root.write_string_attribute("release_tailsim_git_hash", request.tailsim_git_hash);
    root.write_string_attribute("release_notes", request.notes);
    root.write_string_attribute("release_candidate_file", candidate_name);
    root.write_string_attribute("release_candidate_sha256", meta.candidate_sha256);
    root.write_string_attribute("release_accepted", accepted);
    std::vector<std::string> tables;
    collect_tables(root, tables);
    for (const std::string& path : tables) complete_valid_ranges(root.open_dataset(path.substr(1)));
  });
}

// release_accepted for the candidate whose bytes are at `temp`; InputError when it holds no
// passing record of its own tables and the request does not say --unaccepted.
std::string acceptance_of(const fs::path& temp, const fs::path& candidate,
                          const ReleaseRequest& request) {
  const hdf5::File file = hdf5::File::open(temp);
  const std::string problem = acceptance_problem(file.root());
  if (problem.empty()) {
    const AcceptanceRecord r = *read_acceptance_record(file.root());
    return "yes (campaign " + r.campaign_path + ", sha256 " + r.campaign_sha256 + ")";
  }
  if (request.unaccepted) return "no (published with --unaccepted: " + problem + ")";
  throw InputError({}, "not accepted: " + problem,
                   "run 'tailsim accept CAMPAIGN.toml " + candidate.string() +
                       "' first, or publish with --unaccepted (recorded in the file for good)");
}

}  // namespace

std::string utc_now_iso8601() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

PublishedFile write_published_database(const fs::path& candidate, const fs::path& target,
                                       const ReleaseRequest& request,
                                       const std::function<void(const fs::path&)>& check) {
  // Read once, hash those bytes and check those bytes: a candidate changed meanwhile on
  // disk cannot slip in between the hash and the copy.
  const std::string bytes = read_bytes(candidate);
  PublishedFile meta;
  meta.version = request.version.to_string();
  meta.created_utc = request.created_utc.empty() ? utc_now_iso8601() : request.created_utc;
  meta.candidate_sha256 = sha256_hex(bytes);
  write_file_atomically(target, Publish::no_clobber, [&](const fs::path& temp) {
    write_bytes(temp, bytes);
    try {
      const AeroDatabase db = read_aero_database(temp);  // schema, major version, tables
      if (db.identity().kind == DatabaseKind::published)
        throw InputError({}, "the file is already a published database",
                         "publish the candidate written by 'tailsim build'");
      const std::string accepted = acceptance_of(temp, candidate, request);
      const std::string published =
          completed(temp, bytes, request, meta, candidate.filename().string(), accepted);
      write_bytes(temp, published);
      (void)read_aero_database(temp);  // the finished file reads back
      meta.sha256 = sha256_hex(published);
      meta.size = published.size();
    } catch (const InputError& e) {
      InputLocation where = e.where();
      where.file = candidate.string();
      throw InputError(std::move(where), e.problem(), e.fix());
    }
    if (check) check(temp);
  });
  return meta;
}

ReleaseInfo read_release_info(const fs::path& published) {
  const hdf5::File file = hdf5::File::open(published);
  const hdf5::Group root = file.root();
  if (!root.has_attribute("release_version") ||
      root.read_string_attribute("kind") != to_string(DatabaseKind::published))
    throw root.error("not a published tailsim database (no release metadata)",
                     "give a file written by 'tailsim db publish'");
  ReleaseInfo r;
  r.version = root.read_string_attribute("release_version");
  r.created_utc = root.read_string_attribute("release_created_utc");
  r.tailsim_version = root.read_string_attribute("release_tailsim_version");
  r.tailsim_git_hash = root.read_string_attribute("release_tailsim_git_hash");
  r.notes = root.read_string_attribute("release_notes");
  r.candidate_file = root.read_string_attribute("release_candidate_file");
  r.candidate_sha256 = root.read_string_attribute("release_candidate_sha256");
  if (root.has_attribute("release_accepted"))
    r.accepted = root.read_string_attribute("release_accepted");
  return r;
}

std::vector<std::string> table_paths(const fs::path& file) {
  const hdf5::File f = hdf5::File::open(file);
  std::vector<std::string> out;
  collect_tables(f.root(), out);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace tailsim::database_builder
