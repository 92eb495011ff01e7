#pragma once
/// The SYNTHETIC single-engine trainer (not a real aircraft): the second aircraft of issue 23,
/// made to prove that every command and the pipeline take any aircraft. Its numbers are
/// synthetic, published-like for a light single (Cessna-172-class public figures as
/// inspiration, none copied as a real aircraft's): wing 16.2 m^2, span 11 m, chord 1.5 m;
/// tail 2.0 m^2 of aspect ratio 4.0 at 4.6 m, 38 % chord elevator with stops -25/+20 deg;
/// one engine, a 1.9 m propeller at 40 rev/s; loadings at 1,900 and 2,450 lb (analysis
/// weight 2,200 lb); a lighter elevator circuit; its own downwash geometry and tail 3-D
/// constants for its section data's deflections (synthetic/section_data.h,
/// synthetic_trainer_tail()). data/aircraft/trainer.toml writes it out (a test keeps the two
/// equal field by field).
///
/// The truth of its SYNTHETIC flight-test campaign (data/campaigns/trainer/, docs/campaign.md)
/// is built from it by the same builder as any campaign, from published-like linear totals:
///   flaps 0, CT 0   CLa 4.8, Cma -0.89, Cmq -12.4, Cmde -1.00 per rad (docs/campaign.md has
///                   every number) at alpha -2 .. 12 deg every 2 deg, each at its trim
///                   elevator (Cm = 0 there);
///   flaps 20        + dCL 0.35 (dCZ = -0.35), dCm -0.05, dCD 0.015;
///   CT 0.12         + slipstream lift dCZ = -0.25 CT;
///   CLmax           1.45, 1.85, 2.00 at flaps 0, 20, 30 deg (30 deg: no flight data, CDmin
///                   +0.015). Standard errors are zero (no estimates).

#include "aircraft/aircraft_definition.h"
#include "core/aero_database.h"
#include "database_builder/database_build.h"
#include "database_builder/estimated_totals.h"

namespace tailsim::synthetic {

/// The trainer as an aircraft definition (name "synthetic-trainer").
aircraft::AircraftDefinition reference_trainer_aircraft();

/// The trainer's truth totals (above).
database_builder::EstimatedTotals reference_trainer_totals();

/// Everything the trainer's truth build takes: the aircraft's geometry, tail constants,
/// downwash, power, engines and mass properties, the totals above and the noise-free
/// SYNTHETIC section data generated in code (90 kt: `clean` clean, `glaze` iced).
database_builder::BuildInputs reference_trainer_inputs();

/// The truth database "reference-trainer" (kind reference). Deterministic.
AeroDatabase reference_trainer();

}  // namespace tailsim::synthetic
