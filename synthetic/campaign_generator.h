#pragma once
/// The SYNTHETIC flight-test campaigns (docs/campaign.md): maneuvers flown by the simulator
/// against a truth database (the built-in reference Twin Otter, or the SYNTHETIC trainer's
/// truth, synthetic/reference_trainer.h: nonlinear in alpha with stall, clean and iced tail)
/// at the aircraft's analysis weight, sampled at 50 Hz, with sensor noise, constant
/// sensor biases and light turbulence, written as tailsim flight-data CSV files (one per
/// maneuver, docs/data-formats.md) plus a campaign TOML listing the maneuvers, their
/// estimation/validation split, the truth database and the seed.
///
/// Deterministic: every random number comes from std::mt19937_64 seeded per maneuver from
/// (seed, maneuver index) through splitmix64, turned into normals by Box-Muller (no standard
/// library distribution), so the same seed gives bit-identical files on any thread count.
///
/// Sensor model (measured = true + bias + white noise), SI inside, units of the files:
///   V 0.1 m/s; alpha, beta 0.05 deg; p, q, r 0.05 deg/s; phi, theta 0.05 deg; psi 0.1 deg;
///   ax, ay, az 0.01 m/s^2; surfaces 0.02 deg; altitude 0.5 m (values in CampaignSensors).
/// Turbulence: equivalent-surface disturbances (first-order Gauss-Markov, docs/campaign.md)
/// added to the surfaces that drive the simulation but not to the recorded ones.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "aircraft/aircraft_definition.h"
#include "core/aero_database.h"
#include "core/units.h"
#include "flight_data/maneuver.h"

namespace tailsim::synthetic {

/// longitudinal: elevator input only; lateral: aileron then rudder; combined: elevator,
/// then aileron, then rudder in one record (SIDPAC-style multi-axis maneuver).
enum class ManeuverAxis { longitudinal, lateral, combined };
const char* to_string(ManeuverAxis axis);

/// Input shapes, each a sequence of pulses of unit width dt, alternating in sign:
/// doublet 1-1, 2-1-1, 3-2-1-1 (Klein & Morelli 2006, ch. 9).
enum class InputShape { doublet, two_one_one, three_two_one_one };
const char* to_string(InputShape shape);

/// One maneuver of the campaign plan. The surfaces with an input are those of its axis
/// (longitudinal: elevator; lateral: aileron, rudder; combined: all three).
struct ManeuverPlan {
  std::string id;  ///< e.g. "f10_ct007_clean_cmb_e3211_a211_rdbl_90kt"
  double flap_deg = 0.0;
  double thrust_coefficient = 0.0;
  IceState ice = IceState::clean;
  double kcas_kt = 0.0;  ///< trim calibrated airspeed
  ManeuverAxis axis = ManeuverAxis::longitudinal;
  std::optional<InputShape> elevator, aileron, rudder;
  bool validation = false;  ///< held out of estimation
};

/// The shipped plan (docs/campaign.md): flaps 0, 10, 20 deg x CT 0, 0.07, 0.14; per
/// configuration five clean combined maneuvers for estimation at speeds from high cruise
/// down to 1.2-1.27 Vs (trim alpha about -1..+6.5 deg); for validation a held-out clean
/// longitudinal maneuver and an iced-tail maneuver (longitudinal at CT 0 and 0.14,
/// lateral-directional at CT 0.07), plus a held-out clean lateral-directional one at CT 0.07.
std::vector<ManeuverPlan> reference_campaign_plan();

/// The SYNTHETIC trainer's plan (docs/campaign.md): flaps 0 and 20 deg x CT 0 and 0.12; per
/// configuration five clean combined maneuvers for estimation from cruise down to about
/// 1.25 Vs (trim alpha about -1 .. +7 deg); for validation a held-out clean longitudinal
/// maneuver per configuration, a clean lateral-directional one at flaps 0, CT 0.12, and an
/// iced-tail longitudinal one at flaps 0 and at flaps 20 (CT 0).
std::vector<ManeuverPlan> trainer_campaign_plan();

/// Input schedule of a maneuver: start time and unit width of each surface's input (s),
/// amplitude (rad), and the record length (s).
struct InputTiming {
  InputShape shape = InputShape::doublet;
  double start_s = 0.0, dt_s = 0.0, amplitude_rad = 0.0;
  double end_s() const;  ///< last edge of the input (its ramps excluded)
};
struct ManeuverSchedule {
  std::optional<InputTiming> elevator, aileron, rudder;
  double duration_s = 0.0;
};
ManeuverSchedule maneuver_schedule(const ManeuverPlan& plan);

struct CampaignOptions {
  std::uint64_t seed = 2026;
  bool noise = true;           ///< white sensor noise
  bool biases = true;          ///< constant sensor biases
  bool turbulence = true;      ///< equivalent-surface turbulence
  double altitude_m = 1524.0;  ///< 5,000 ft, the NASA icing flights' test altitude
  double sample_rate_hz = 50.0;
};

/// The constant biases added to the measurements when CampaignOptions::biases (SI).
struct SensorBiases {
  double ax = 0.03, ay = -0.02, az = 0.05;                                                ///< m/s^2
  double p = 0.2 * units::kDegree, q = -0.15 * units::kDegree, r = 0.1 * units::kDegree;  ///< rad/s
};
SensorBiases campaign_biases();

/// Flies maneuver `index` of `plan` against `truth` as `aircraft` (its analysis weight's
/// mass, its elevator circuit and pilot) and returns it as recorded (channels in the CSV's
/// units, metadata as the CSV carries it, `aircraft_label` as its aircraft). Throws
/// InputError when the trim fails.
flight_data::Maneuver generate_maneuver(const AeroDatabase& truth,
                                        const aircraft::AircraftDefinition& aircraft,
                                        const std::string& aircraft_label, const ManeuverPlan& plan,
                                        std::size_t index, const CampaignOptions& options);
/// The same as the Twin Otter (aircraft::twin_otter(), "DHC-6 Twin Otter (SYNTHETIC)").
flight_data::Maneuver generate_maneuver(const AeroDatabase& truth, const ManeuverPlan& plan,
                                        std::size_t index, const CampaignOptions& options);

/// Writes `m` as a tailsim flight-data CSV (metadata lines, `<channel>_<unit>` header,
/// 7 significant digits in the channels' own units: 1e-7 relative, far below the sensor noise),
/// atomically.
void write_maneuver_csv(const std::filesystem::path& path, const flight_data::Maneuver& m);

struct CampaignSummary {
  std::vector<std::string> files;  ///< written, relative to the directory, plan order
  std::size_t bytes = 0;
};

/// One SYNTHETIC campaign: the aircraft it is flown as, its truth, its plan and what its
/// campaign.toml says (title, name, description, the truth's source, the truth-recovery bounds in
/// the tables' units, the pipeline's build campaign and any real NASA maneuvers).
struct CampaignDefinition {
  aircraft::AircraftDefinition aircraft;
  std::string aircraft_label;  ///< the records' `# aircraft:`
  AeroDatabase truth;
  std::vector<ManeuverPlan> plan;
  std::string title;  ///< campaign.toml's first line
  std::string name, description;
  std::string truth_source;
  std::string recovery_bounds;  ///< TOML inline-table body: "\"wing_body/CX_wb\" = 0.01, ..."
  std::string build;            ///< [pipeline] build, relative to the campaign file
  std::string nasa_folder;      ///< empty: no real maneuvers
  std::vector<std::pair<std::string, std::string>> nasa;  ///< file, output-error model
};

/// The Twin Otter's (data/campaign/) and the SYNTHETIC trainer's (data/campaigns/trainer/).
CampaignDefinition twin_otter_campaign();
CampaignDefinition trainer_campaign();

/// Generates every maneuver of the campaign's plan into `directory` (created if needed) and
/// writes `directory`/campaign.toml. threads as simulator::parallel_map.
CampaignSummary generate_campaign(const CampaignDefinition& campaign,
                                  const std::filesystem::path& directory,
                                  const CampaignOptions& options, unsigned threads = 0);
/// The Twin Otter's.
CampaignSummary generate_campaign(const std::filesystem::path& directory,
                                  const CampaignOptions& options, unsigned threads = 0);

}  // namespace tailsim::synthetic
