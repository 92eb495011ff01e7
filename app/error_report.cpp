#include "app/error_report.h"

#include <cstdio>
#include <new>
#include <nlohmann/json.hpp>
#include <string>

#include "core/input_error.h"
#include "core/numerical_error.h"

namespace tailsim::cli {
namespace {

const char* kind_name(ExitCode code) {
  switch (code) {
    case kBadInput: return "bad_input";
    case kBadUsage: return "bad_usage";
    case kNumericalFailure: return "numerical";
    default: return "internal";
  }
}

}  // namespace

ExitCode report_error(const std::exception& e, bool json) {
  nlohmann::json error = nlohmann::json::object();
  ExitCode code = kInternalError;
  std::string line;
  if (const auto* input = dynamic_cast<const InputError*>(&e)) {
    code = kBadInput;
    line = std::string("tailsim: error: ") + e.what();
    const InputLocation& where = input->where();
    if (!where.file.empty()) error["file"] = where.file;
    if (where.line) error["line"] = *where.line;
    if (where.column) error["column"] = *where.column;
    if (!where.channel.empty()) error["key"] = where.channel;
    if (where.sample) error["sample"] = *where.sample;
    if (!input->fix().empty()) error["fix"] = input->fix();
  } else if (const auto* numerical = dynamic_cast<const NumericalError*>(&e)) {
    code = kNumericalFailure;
    line = "tailsim: numerical failure (" + std::string(to_string(numerical->failure())) +
           "): " + e.what();
    if (!numerical->subject().empty()) error["key"] = numerical->subject();
    if (!numerical->hint().empty()) error["fix"] = numerical->hint();
  } else if (dynamic_cast<const std::bad_alloc*>(&e) != nullptr) {
    // Every size an input can ask for is bounded by a documented limit; running out of
    // memory anyway means the machine is too small for a legitimate input.
    code = kBadInput;
    line =
        "tailsim: error: out of memory (the input needs more memory than this machine has; "
        "see the size limits in docs/ or split the input)";
  } else {
    line = std::string(
               "tailsim: internal error (a bug in tailsim, not in your input; please report it "
               "with the command line): ") +
           e.what();
  }
  std::fprintf(stderr, "%s\n", line.c_str());
  if (json) {
    error["message"] = line.substr(std::string("tailsim: ").size());
    error["kind"] = kind_name(code);
    error["exit_code"] = static_cast<int>(code);
    const std::string text = nlohmann::json{{"error", error}}.dump(
        2, ' ', false, nlohmann::json::error_handler_t::replace);
    std::fprintf(stdout, "%s\n", text.c_str());
  }
  return code;
}

}  // namespace tailsim::cli
