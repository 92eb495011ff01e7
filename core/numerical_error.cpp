#include "core/numerical_error.h"

namespace tailsim {
namespace {

// "subject: problem (hint: ...)", built with append() (see input_error.cpp).
std::string format(const std::string& subject, const std::string& problem,
                   const std::string& hint) {
  std::string s;
  if (!subject.empty()) s.append(subject).append(": ");
  s.append(problem);
  if (!hint.empty()) s.append(" (hint: ").append(hint).append(")");
  return s;
}

}  // namespace

std::string_view to_string(NumericalFailure failure) {
  switch (failure) {
    case NumericalFailure::left_table_range: return "left_table_range";
    case NumericalFailure::left_atmosphere_range: return "left_atmosphere_range";
    case NumericalFailure::non_finite: return "non_finite";
    case NumericalFailure::not_converged: return "not_converged";
    case NumericalFailure::singular: return "singular";
  }
  return "unknown";
}

NumericalError::NumericalError(NumericalFailure failure, std::string subject, std::string problem,
                               std::string hint)
    : std::runtime_error(format(subject, problem, hint)),
      failure_(failure),
      subject_(std::move(subject)),
      problem_(std::move(problem)),
      hint_(std::move(hint)) {}

}  // namespace tailsim
