#include "app/data_commands.h"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/exit_code.h"
#include "flight_data/campaign_hdf5.h"
#include "flight_data/maneuver.h"
#include "flight_data/read_maneuver.h"

namespace tailsim::cli {
namespace {

using flight_data::Maneuver;

struct DataInfoOptions {
  std::vector<std::string> files;
  bool json = false;
};

struct DataConvertOptions {
  std::vector<std::string> files;
  std::string out;
};

/// Every file is read (and checked) before anything is printed or written, so one bad
/// file fails the whole command with nothing half-done.
std::vector<Maneuver> read_all(const std::vector<std::string>& files) {
  std::vector<Maneuver> all;
  for (const auto& f : files) {
    auto maneuvers = flight_data::read_maneuvers(f);
    std::move(maneuvers.begin(), maneuvers.end(), std::back_inserter(all));
  }
  return all;
}

struct ChannelRange {
  double min, max;
};

ChannelRange range_in_source_unit(const flight_data::Channel& c) {
  const auto values = c.in_source_unit();
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  return {*lo, *hi};
}

nlohmann::json optional_text(const std::string& s) {
  return s.empty() ? nlohmann::json(nullptr) : nlohmann::json(s);
}

nlohmann::json info_json(const Maneuver& m) {
  const auto& meta = m.metadata();
  nlohmann::json channels = nlohmann::json::array();
  for (const auto& c : m.channels()) {
    const auto r = range_in_source_unit(c);
    channels.push_back({{"name", c.name}, {"unit", c.unit.text}, {"min", r.min}, {"max", r.max}});
  }
  return {{"path", meta.source_file},
          {"aircraft", optional_text(meta.aircraft)},
          {"maneuver", meta.maneuver_id},
          {"test_date", optional_text(meta.test_date)},
          {"description", optional_text(meta.description)},
          {"samples", m.samples()},
          {"rate_hz", m.rate_hz()},
          {"duration_s", m.duration_s()},
          {"channels", channels}};
}

void print_info(const Maneuver& m) {
  const auto& meta = m.metadata();
  const auto or_dash = [](const std::string& s) { return s.empty() ? std::string("-") : s; };
  fmt::print("{}\n", meta.source_file);
  fmt::print("  aircraft     {}\n", or_dash(meta.aircraft));
  fmt::print("  maneuver     {}   date {}\n", meta.maneuver_id, or_dash(meta.test_date));
  if (!meta.description.empty()) fmt::print("  description  {}\n", meta.description);
  fmt::print("  samples      {} at {:.6g} Hz, {:.6g} s\n", m.samples(), m.rate_hz(),
             m.duration_s());
  fmt::print("  channels     {}\n", m.channels().size());
  fmt::print("    {:<12} {:<12} {:>14} {:>14}\n", "name", "unit", "min", "max");
  for (const auto& c : m.channels()) {
    const auto r = range_in_source_unit(c);
    fmt::print("    {:<12} {:<12} {:>14.6g} {:>14.6g}\n", c.name, c.unit.text, r.min, r.max);
  }
}

}  // namespace

void add_data_commands(CLI::App& app, int& result) {
  auto* data = app.add_subcommand("data", "Maneuver files: look at them, convert them");
  data->require_subcommand(1);

  auto info_opts = std::make_shared<DataInfoOptions>();
  auto* info = data->add_subcommand(
      "info", "Print metadata, sampling and channel ranges (in the file's own units)");
  info->add_option("FILE", info_opts->files, "CSV, SIDPAC .mat or tailsim campaign .h5 files")
      ->required();
  info->add_flag("--json", info_opts->json, "Write one JSON document to stdout");
  info->callback([info_opts, &result] {
    const auto maneuvers = read_all(info_opts->files);
    if (info_opts->json) {
      nlohmann::json files = nlohmann::json::array();
      for (const auto& m : maneuvers) files.push_back(info_json(m));
      std::puts(nlohmann::json{{"files", files}}.dump(2).c_str());
    } else {
      for (std::size_t i = 0; i < maneuvers.size(); ++i) {
        if (i) std::puts("");
        print_info(maneuvers[i]);
      }
    }
    result = kSuccess;
  });

  auto convert_opts = std::make_shared<DataConvertOptions>();
  auto* convert = data->add_subcommand(
      "convert", "Check maneuver files and write them as one tailsim campaign HDF5 file");
  convert->add_option("FILE", convert_opts->files, "CSV, SIDPAC .mat or tailsim campaign .h5 files")
      ->required();
  convert->add_option("--out", convert_opts->out, "Campaign file to write (.h5)")->required();
  convert->callback([convert_opts, &result] {
    const auto maneuvers = read_all(convert_opts->files);
    flight_data::write_campaign(convert_opts->out, maneuvers);
    std::fprintf(stderr, "wrote %zu maneuver(s) to %s\n", maneuvers.size(),
                 convert_opts->out.c_str());
    result = kSuccess;
  });
}

}  // namespace tailsim::cli
