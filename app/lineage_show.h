#pragma once
/// What `tailsim db show` prints of a database's history, and `tailsim db log`: its
/// /provenance, what it was derived from and its lineage (database_builder/lineage.h), and
/// its acceptance (database_builder/acceptance_record.h; for a published file also
/// release_accepted). Files written before these were recorded say "not recorded".

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace tailsim::cli {

/// {"provenance": {name: value} | null, "derived_from": {"operation", "version", "sha256",
/// "file"} | null, "lineage": [steps newest first, without provenance], "acceptance":
/// {record..., "tables_match", "release_accepted"} | null}: the keys db show --json adds.
nlohmann::json history_json(const std::filesystem::path& file);

/// The same for the terminal: provenance, derived from, lineage, acceptance sections.
void print_history(const std::filesystem::path& file);

/// `db log`: the chain newest first, one block per step (operation, when, parameters,
/// SHA-256, derived from, acceptance), or {"file", "steps": [...]} with their provenance.
void print_log(const std::filesystem::path& file, bool json);

/// A published file's release_accepted: "not recorded" before it was recorded,
/// "unreadable" for a file that cannot be read.
std::string release_accepted_of(const std::filesystem::path& file);

}  // namespace tailsim::cli
