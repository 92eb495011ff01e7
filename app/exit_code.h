#pragma once
/// Exit codes of the tailsim command line (../shared/docs/cli-contract.md).

namespace tailsim::cli {

enum ExitCode : int {
  kSuccess = 0,
  kBadInput = 1,          ///< bad input file or option value, or failed acceptance
  kBadUsage = 2,          ///< unknown option, missing argument, ...
  kNumericalFailure = 3,  ///< a computation left a table's or the atmosphere's range, met a
                          ///< non-finite value or did not converge (core/numerical_error.h)
  kInternalError = 4,     ///< any other exception: a bug in tailsim (the message says so)
};

}  // namespace tailsim::cli
