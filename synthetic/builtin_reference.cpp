#include "synthetic/builtin_reference.h"

#include <stdexcept>

#include "aircraft/twin_otter.h"
#include "synthetic/reference_trainer.h"
#include "synthetic/reference_twin_otter.h"

namespace tailsim::synthetic {

namespace {

constexpr const char* kTwinOtter = "reference";
constexpr const char* kTrainer = "reference-trainer";

std::string spec_or_throw(std::string_view name) {
  if (const auto spec = builtin_reference_spec(name)) return *spec;
  throw std::invalid_argument("no built-in reference database '" + std::string(name) + "'");
}

}  // namespace

std::optional<std::string> builtin_reference_spec(std::string_view name) {
  if (name == kTwinOtter || name == "reference-twin-otter") return kTwinOtter;
  if (name == kTrainer) return kTrainer;
  return std::nullopt;
}

std::vector<std::string> builtin_reference_specs() { return {kTwinOtter, kTrainer}; }

AeroDatabase builtin_reference(std::string_view name) {
  return spec_or_throw(name) == kTrainer ? reference_trainer() : reference_twin_otter();
}

database_builder::EstimatedTotals builtin_reference_totals(std::string_view name) {
  return spec_or_throw(name) == kTrainer ? reference_trainer_totals()
                                         : reference_twin_otter_totals();
}

aircraft::AircraftDefinition builtin_reference_aircraft(std::string_view name) {
  return spec_or_throw(name) == kTrainer ? reference_trainer_aircraft() : aircraft::twin_otter();
}

}  // namespace tailsim::synthetic
