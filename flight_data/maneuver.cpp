#include "flight_data/maneuver.h"

#include <algorithm>
#include <array>

#include "core/input_error.h"
#include "core/quoted_text.h"
#include "flight_data/location.h"

namespace tailsim::flight_data {
namespace {

std::string channel_list(const std::vector<Channel>& channels) {
  std::string list;
  for (const Channel& c : channels) list += (list.empty() ? "" : ", ") + c.name;
  return list;
}

}  // namespace

std::string_view to_string(const std::optional<IceState>& ice) {
  return ice ? tailsim::to_string(*ice) : "unknown";
}

bool read_ice_state(std::string_view text, std::optional<IceState>& ice) {
  if (text == "unknown") {
    ice.reset();
    return true;
  }
  const std::optional<IceState> state = parse_ice_state(text);
  if (state) ice = *state;
  return state.has_value();
}

std::vector<double> Channel::in_source_unit() const {
  std::vector<double> out(si.size());
  std::transform(si.begin(), si.end(), out.begin(), [&](double v) { return unit.from_si(v); });
  return out;
}

Maneuver::Maneuver(Metadata metadata, std::vector<Channel> channels)
    : metadata_(std::move(metadata)), channels_(std::move(channels)) {
  const auto fail = [&](const std::string& channel, std::string problem, std::string fix) {
    return InputError(in_file(metadata_.source_file, channel),
                      "maneuver " + quoted_text(metadata_.maneuver_id) + ": " + std::move(problem),
                      std::move(fix));
  };
  const auto t = std::find_if(channels_.begin(), channels_.end(),
                              [](const Channel& c) { return c.name == "t"; });
  if (t == channels_.end()) {
    throw fail("t", "no time channel 't'; channels: " + channel_list(channels_),
               "add a time column t_s (seconds)");
  }
  time_index_ = static_cast<std::size_t>(t - channels_.begin());
  if (t->si.size() < 2) {
    throw fail("t", "has " + std::to_string(t->si.size()) + " sample(s)",
               "a maneuver needs at least two samples");
  }
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    const Channel& c = channels_[i];
    if (c.si.size() != t->si.size()) {
      throw fail(c.name,
                 "has " + std::to_string(c.si.size()) + " samples but t has " +
                     std::to_string(t->si.size()),
                 "give every channel one value per time sample");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (channels_[j].name == c.name) {
        throw fail(c.name, "appears twice", "give each channel a unique name");
      }
    }
  }
}

double Maneuver::duration_s() const { return time().back() - time().front(); }

double Maneuver::sample_interval_s() const {
  const std::span<const double> t = time();
  std::vector<double> steps(t.size() - 1);
  for (std::size_t i = 1; i < t.size(); ++i) steps[i - 1] = t[i] - t[i - 1];
  const auto mid = steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2);
  std::nth_element(steps.begin(), mid, steps.end());
  if (steps.size() % 2 == 1) return *mid;
  return 0.5 * (*mid + *std::max_element(steps.begin(), mid));
}

double Maneuver::rate_hz() const { return 1.0 / sample_interval_s(); }

bool Maneuver::has(std::string_view name) const {
  return std::any_of(channels_.begin(), channels_.end(),
                     [&](const Channel& c) { return c.name == name; });
}

const Channel& Maneuver::channel(std::string_view name) const {
  for (const Channel& c : channels_)
    if (c.name == name) return c;
  throw InputError(in_file(metadata_.source_file, std::string(name)),
                   "maneuver " + quoted_text(metadata_.maneuver_id) + " has no channel '" +
                       std::string(name) + "'; it has: " + channel_list(channels_),
                   "use one of the channels listed, or add the channel to the file");
}

Maneuver Maneuver::slice(std::size_t begin, std::size_t end) const {
  if (end > samples() || begin + 2 > end) {
    throw InputError(in_file(metadata_.source_file),
                     "maneuver " + quoted_text(metadata_.maneuver_id) + ": slice [" +
                         std::to_string(begin) + ", " + std::to_string(end) +
                         ") is not a range of at least two of its " + std::to_string(samples()) +
                         " samples",
                     "choose 0 <= begin, begin + 2 <= end <= " + std::to_string(samples()));
  }
  std::vector<Channel> cut;
  cut.reserve(channels_.size());
  for (const Channel& c : channels_) {
    cut.push_back({c.name,
                   c.unit,
                   {c.si.begin() + static_cast<std::ptrdiff_t>(begin),
                    c.si.begin() + static_cast<std::ptrdiff_t>(end)}});
  }
  return Maneuver(metadata_, std::move(cut));
}

}  // namespace tailsim::flight_data
