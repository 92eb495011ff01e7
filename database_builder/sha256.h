#pragma once
/// The builder's and registry's fingerprints are core's SHA-256 (core/sha256.h), which the
/// HDF5 seal also uses; the names stay reachable here for the builder's callers.

#include "core/sha256.h"

namespace tailsim::database_builder {

using tailsim::BoundedDigest;
using tailsim::is_sha256_hex;
using tailsim::sha256_file;
using tailsim::sha256_hex;
using tailsim::sha256_regular_file;

}  // namespace tailsim::database_builder
