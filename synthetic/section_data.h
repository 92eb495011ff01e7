#pragma once
/// SYNTHETIC tailplane section data that reproduce the published features of the OSU
/// Twin Otter tailplane tests (Hiltner 1998 §3.2.1 and Appendix D; the measured data
/// themselves were not published): Baseline / S&C / LEWICE ice, 60 and 100 kt, elevator
/// -26.6, -20, -10, 0, +10, +14.2 deg, alpha -24 .. +12 deg in 1 deg steps plus the
/// published feature points. The model, per run (angles in deg in the formulas):
///   lift    Cl = Cl0(de) + a(de)*alpha inside the Appendix D linear range [lo, hi], with
///           Cl0 = c_f*35*tanh(de/35) (flap lift, saturating at large |de|); from lo down to
///           the stall alpha_s a power-law rounding Cl_s + k*(alpha - alpha_s)^n that meets
///           the line with its slope (C1) and is flat at the stall; past stall a smooth
///           rise D*(1 - exp(-((alpha_s - alpha)/w)^2)); mirrored at the positive stall.
///           alpha_s = alpha_s0(ice) - 0.194*de (through -8.2 at de = 0 and -4.32 at
///           de = -20, LEWICE); n per ice from the published Clmax at de = 0; c_f from
///           LEWICE's Cl = -1.21 at de = -20. Baseline at 60 kt stalls 2 deg higher.
///   hinge   Ch = Ch(alpha=0; de) + ch_alpha(de)*alpha (Appendix D), flattening past stall,
///           plus the ice rise: +0.02 (more at de > 0) over 0.6 deg at stall for S&C
///           (abrupt), over 4 deg from 2.02 deg before stall for LEWICE (gradual); sized so
///           that at de = +14.2 LEWICE exceeds clean by 0.05 at alpha = -14.
///   drag, Cm  profile and separation drag; flap and post-stall pitching moment.
/// docs/windtunnel-data.md derives every constant. Deterministic: the same options give
/// the same data on every run (noise from mt19937_64, Box-Muller).

#include <cstdint>

#include "windtunnel_data/section_run.h"

namespace tailsim::synthetic {

struct SyntheticOptions {
  std::uint64_t seed = 1998;
  /// Add Gaussian measurement noise, sigma Cl 2e-4, Cd 1e-4, Cm 2e-4, Ch 1e-4.
  bool noise = true;
};

/// Every run of the synthetic OSU Twin Otter section-1 data set, provenance synthetic.
windtunnel_data::SectionDataSet synthetic_osu_twin_otter(const SyntheticOptions& options = {});

/// The SYNTHETIC trainer's tailplane (synthetic/reference_trainer.h; not a real aircraft),
/// the same model with its own published-like parameter set (model 2): a thinner
/// symmetric section (Cl = 0 and Cm = 0 at alpha = 0, de = 0), a 38 % chord elevator at
/// -25, -15, -5, 0, +10, +20 deg, clean stall -14 deg at Clmax -1.15, glaze horn ice (stall
/// -6 deg, Cl -0.48, abrupt hinge rise 0.03, Ch excess over clean 0.06 at alpha = -15 deg
/// and de = +20), ice `clean` and `glaze`, 90 kt (Re 2.2e6) and 55 kt (Re 1.35e6, the clean
/// section stalls 1.5 deg higher), restoring hinge moments at every deflection.
windtunnel_data::SectionDataSet synthetic_trainer_tail(const SyntheticOptions& options = {});

}  // namespace tailsim::synthetic
