#include "core/input_error.h"

namespace tailsim {
namespace {

// "file:line: column 3: channel 'alpha': sample 12: problem (fix: ...)". Built with
// append() only: GCC 12 warns falsely (-Wrestrict, PR 105329) on "literal" + std::string.
std::string format(const InputLocation& w, const std::string& problem, const std::string& fix) {
  std::string s;
  if (!w.file.empty()) {
    s.append(w.file);
    if (w.line) s.append(":").append(std::to_string(*w.line));
    s.append(": ");
  } else if (w.line) {
    s.append("line ").append(std::to_string(*w.line)).append(": ");
  }
  if (w.column) s.append("column ").append(std::to_string(*w.column)).append(": ");
  // A command-line option ("--model") is named as one, not as a data channel.
  const bool option = w.channel.rfind("--", 0) == 0;
  if (!w.channel.empty())
    s.append(option ? "option '" : "channel '").append(w.channel).append("': ");
  if (w.sample) s.append("sample ").append(std::to_string(*w.sample)).append(": ");
  s.append(problem);
  if (!fix.empty()) s.append(" (fix: ").append(fix).append(")");
  return s;
}

}  // namespace

InputError::InputError(InputLocation where, std::string problem, std::string fix)
    : std::runtime_error(format(where, problem, fix)),
      where_(std::move(where)),
      problem_(std::move(problem)),
      fix_(std::move(fix)) {}

InputError InputError::in_file(const std::string& file) const {
  InputLocation w = where_;
  w.file = file;
  return InputError(std::move(w), problem_, fix_);
}

}  // namespace tailsim
