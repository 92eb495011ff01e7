#include "flight_data/maneuver_checks.h"

#include <cmath>
#include <cstdio>

#include "flight_data/channel_vocabulary.h"
#include "flight_data/location.h"

namespace tailsim::flight_data {
namespace {

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", x);
  return buffer;
}

std::string seconds(double s) { return number(s) + " s"; }

}  // namespace

std::vector<std::string> default_required_channels() {
  return {"t",     "V",  "alpha", "beta", "p",        "q",       "r",     "phi",
          "theta", "ax", "ay",    "az",   "elevator", "aileron", "rudder"};
}

InputLocation SampleOrigin::locate(std::size_t sample, std::size_t channel_index,
                                   const std::string& channel) const {
  if (!lines.empty()) return at_cell(file, lines.at(sample), channel_index + 1, channel);
  InputLocation where = in_file(file, channel);
  where.sample = sample;
  return where;
}

void check_maneuver(const Maneuver& maneuver, const CheckOptions& options,
                    const SampleOrigin& origin) {
  const std::vector<Channel>& channels = maneuver.channels();
  for (const std::string& name : options.required_channels) {
    if (maneuver.has(name)) continue;
    std::string present;
    for (const Channel& c : channels) present += (present.empty() ? "" : ", ") + c.name;
    const KnownChannel* k = find_known_channel(name);
    throw InputError(in_file(origin.file, name),
                     "required channel '" + name + "'" +
                         (k ? " (" + std::string(k->description) + ")" : "") +
                         " is missing; the file has: " + present,
                     "add a column " + name + "_<unit>, or read without requiring " + name);
  }

  std::size_t time_index = 0;
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const Channel& c = channels[i];
    if (c.name == "t") time_index = i;
    for (std::size_t s = 0; s < c.si.size(); ++s) {
      if (!std::isfinite(c.si[s])) {
        throw InputError(origin.locate(s, i, c.name),
                         std::string("value is ") + (std::isnan(c.si[s]) ? "NaN" : "infinite"),
                         "replace it with a measured value or cut the maneuver before it");
      }
    }
  }

  const std::span<const double> t = maneuver.time();
  for (std::size_t s = 1; s < t.size(); ++s) {
    if (t[s] <= t[s - 1]) {
      throw InputError(origin.locate(s, time_index, "t"),
                       "time " + seconds(t[s]) + " does not increase (previous sample " +
                           seconds(t[s - 1]) + ")",
                       "sort the rows by time and remove repeated samples");
    }
  }
  const double median = maneuver.sample_interval_s();
  for (std::size_t s = 1; s < t.size(); ++s) {
    const double dt = t[s] - t[s - 1];
    if (std::abs(dt - median) > options.sampling_tolerance * median) {
      throw InputError(origin.locate(s, time_index, "t"),
                       "irregular sampling: interval " + seconds(dt) + " to this sample " +
                           "differs from the median " + seconds(median) + " by more than " +
                           number(options.sampling_tolerance * 100.0) + " %",
                       "resample to a uniform rate, split the record at the gap, or raise "
                       "the sampling tolerance");
    }
  }
}

}  // namespace tailsim::flight_data
