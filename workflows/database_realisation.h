#pragma once
/// One Monte Carlo realisation of a database (docs/risk.md): the uncertain inputs of sample
/// i drawn from the model (uncertainty_model.h) with SampleRandom(seed, i), and the nominal
/// database changed by them. The changes are smooth (scales, offsets, a linear stretch of
/// the tail's negative-alpha_t axis), so the realised tables keep their shapes and grids;
/// all-zero inputs give tables equal to the nominal bit for bit. The realisation carries no
/// envelope (a stretched axis may not fit the nominal's) and keeps the mass properties.

#include <array>
#include <cstdint>

#include "core/aero_database.h"
#include "workflows/uncertainty_model.h"

namespace tailsim::workflows {

using InputValues = std::array<double, kUncertainInputs>;

/// The inputs of sample `sample` (in the model's units; uncertainty_model.h).
/// `factor` = correlation_factor(model), passed in to be computed once.
InputValues draw_inputs(const UncertaintyModel& model,
                        const std::array<double, kUncertainInputs * kUncertainInputs>& factor,
                        std::uint64_t seed, std::uint64_t sample);

/// The nominal database changed by `x`. InputError when the change leaves the schema
/// (e.g. Cm_wb and CZ_wb on different grids, needed for a c.g. shift) or a stall shift
/// would move the tail's stall angle by more than half of it.
AeroDatabase realised_database(const AeroDatabase& nominal, const InputValues& x);

/// The weight of the realisation, lbf.
double realised_weight(double nominal_lb, const InputValues& x);

}  // namespace tailsim::workflows
