#pragma once
/// Reads one maneuver from a SIDPAC MATLAB level-5 .mat file (E. A. Morelli, SIDPAC V2.0,
/// NASA Langley; layout in Klein & Morelli, "Aircraft System Identification", AIAA 2006):
///   t      N x 1 time from the start of the record (s)          -> channel t
///   fdata  N x (up to 90) doubles, one SIDPAC channel per column -> named channels
///   fds    optional struct: aircraft, maneuver (text or number), test_date, description
///          and other text fields become metadata as in maneuver_metadata.h.
/// Column names and units are fixed by the SIDPAC layout (table in the .cpp and in
/// docs/data-formats.md) and match the NASA Twin Otter CSV export, which kept exactly the
/// columns that are not identically zero; this reader drops the all-zero columns too, so
/// both copies of a maneuver give the same channels in the same order. A non-zero column
/// outside the layout (SIDPAC's unused 19-26, 35-37, 80-90) is kept as `fdata<N>`, unit 1.
/// Before matio reads anything, mat_v5_structure.h checks the whole file (a truncated or
/// damaged file is an InputError, never a shortened channel; v7.3 and level-4 files are
/// refused with how to save them); after, that t and fdata arrived complete.
/// The checks of maneuver_checks.h then run (errors name the channel and the sample).

#include <filesystem>

#include "flight_data/maneuver.h"
#include "flight_data/maneuver_checks.h"

namespace tailsim::flight_data {

Maneuver read_sidpac_mat(const std::filesystem::path& path, const CheckOptions& options = {});

}  // namespace tailsim::flight_data
