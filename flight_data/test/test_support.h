#pragma once
// Test support: a fresh temporary directory per test (removed with everything in it at
// scope exit, so tests write their own small input files and leave nothing behind),
// input_error_from() to inspect the InputError a call throws, and plain_ascii() to check
// that a message echoes no raw bytes.

#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "core/input_error.h"
#include "tests/temp_dir.h"

namespace tailsim::flight_data::test {

using tailsim::test::TempDir;

/// A CSV header with exactly the default required channels, 15 columns.
inline constexpr std::string_view kRequiredHeader =
    "t_s,V_ft/s,alpha_deg,beta_deg,p_deg/s,q_deg/s,r_deg/s,phi_deg,theta_deg,ax_g,ay_g,az_g,"
    "elevator_deg,aileron_deg,rudder_deg\n";

/// `n` rows under kRequiredHeader, 50 Hz from t = 0, constant values except time.
inline std::string required_rows(int n) {
  std::string rows;
  for (int k = 0; k < n; ++k) {
    rows += std::to_string(k * 2 / 100) + "." + (k * 2 % 100 < 10 ? "0" : "") +
            std::to_string(k * 2 % 100) +
            ",100,2,1,0.5,-0.5,0.25,10,3,0.01,0.02,-1,-1.5,0.75,0.1\n";
  }
  return rows;
}

/// True when `message` is printable ASCII only: what an error about ASCII or binary file
/// content must look like once the file's bytes are escaped.
inline bool plain_ascii(std::string_view message) {
  for (const char c : message) {
    if (c < 0x20 || c > 0x7E) return false;
  }
  return true;
}

/// The InputError `f` throws; a std::runtime_error (failing the test) if it throws none.
template <class F>
InputError input_error_from(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  throw std::runtime_error("expected an InputError, but none was thrown");
}

}  // namespace tailsim::flight_data::test
