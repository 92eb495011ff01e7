#pragma once
/// NumericalError: a computation that could not give an answer on valid input: a
/// simulation or solver left a table's or the standard atmosphere's range, met a
/// non-finite value, or did not converge. Not bad input (InputError) and not a bug (any
/// other exception). Solvers catch it where one trial fails and report a status (trim's
/// line search, tuning's rejected step, a pushover that left the model); what reaches
/// the command line exits 3 (../shared/docs/cli-contract.md).

#include <stdexcept>
#include <string>
#include <string_view>

namespace tailsim {

enum class NumericalFailure {
  left_table_range,       ///< a table queried outside an axis whose policy is error
  left_atmosphere_range,  ///< an altitude, pressure or speed outside the atmosphere model
  non_finite,             ///< NaN or infinity met
  not_converged,          ///< an iteration stopped without meeting its tolerance
  singular,               ///< a system without a unique solution (unidentifiable)
};

std::string_view to_string(NumericalFailure failure);

class NumericalError : public std::runtime_error {
 public:
  /// `subject` names what failed (a table, "standard atmosphere", a solver); `problem`
  /// says how; `hint` what may help (may be empty).
  NumericalError(NumericalFailure failure, std::string subject, std::string problem,
                 std::string hint = {});

  NumericalFailure failure() const noexcept { return failure_; }
  const std::string& subject() const noexcept { return subject_; }
  const std::string& problem() const noexcept { return problem_; }
  const std::string& hint() const noexcept { return hint_; }

 private:
  NumericalFailure failure_;
  std::string subject_;
  std::string problem_;
  std::string hint_;
};

}  // namespace tailsim
