#pragma once
/// The built-in `reference` Twin Otter database: a model made from documented public
/// numbers (UIUC derivatives and seed geometry, reference-facts §1 and §8; the synthetic
/// OSU-like tailplane section data turned 3-D, clean and iced; DATCOM downwash; stall and
/// post-stall lift). It is a reference model, not flight-test truth: its identity says so.
/// Deterministic: every call returns the same tables. It is built by the same builder as
/// a campaign (database_build.h) from reference "totals" (docs/database-build.md lists
/// every assumed number):
///   flaps 0, CT 0   the UIUC linear totals at alpha -2 .. 12 deg every 2 deg, each at its
///                   trim elevator de = -(Cm0 + Cma alpha)/Cmde (so Cm = 0 there);
///   flaps 10        + dCL 0.30 (dCZ = -0.30), dCm -0.06, dCD 0.012 (assumed);
///   CT 0.07, 0.14   + slipstream lift dCZ = -0.2 CT (assumed);
///   CLmax           1.60, 1.95, 2.20, 2.45, 2.60 at flaps 0, 10, 20, 30, 40 deg (assumed,
///                   DHC-6-like stall speeds), CDmin +0.010 per 10 deg above 10 (assumed).
/// Standard errors are zero (no estimates).

#include "core/aero_database.h"
#include "database_builder/database_build.h"
#include "database_builder/estimated_totals.h"

namespace tailsim::synthetic {

database_builder::EstimatedTotals reference_twin_otter_totals();

/// Everything the reference build takes, the section data generated in code (noise-free
/// synthetic OSU-like data, 100 kt: Baseline clean, LEWICE iced).
database_builder::BuildInputs reference_twin_otter_inputs();

AeroDatabase reference_twin_otter();

}  // namespace tailsim::synthetic
