#include "flight_data/read_maneuver.h"

#include <algorithm>
#include <cctype>
#include <string>

#include "core/input_error.h"
#include "flight_data/campaign_hdf5.h"
#include "flight_data/csv_reader.h"
#include "flight_data/location.h"
#include "flight_data/sidpac_mat_reader.h"

namespace tailsim::flight_data {

std::vector<Maneuver> read_maneuvers(const std::filesystem::path& path,
                                     const CheckOptions& options) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".csv") return {read_csv(path, options)};
  if (extension == ".mat") return {read_sidpac_mat(path, options)};
  if (extension == ".h5" || extension == ".hdf5") return read_campaign(path, options);
  throw InputError(in_file(path.string()), "unknown flight-data file type '" + extension + "'",
                   "give a .csv, a SIDPAC .mat or a tailsim campaign .h5/.hdf5 file");
}

}  // namespace tailsim::flight_data
