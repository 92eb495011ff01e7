#pragma once
/// What an export names as its source, so a file found later says where it came from.

#include <string>

namespace tailsim::database_builder {

struct ExportLabel {
  std::string source;  ///< the release version X.Y.Z, or the database file's path
  std::string sha256;  ///< of the database file
};

}  // namespace tailsim::database_builder
