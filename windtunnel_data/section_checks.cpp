#include "windtunnel_data/section_checks.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/quoted_text.h"
#include "core/units.h"

namespace tailsim::windtunnel_data {
namespace {

bool same_speed(double a, double b) {
  return std::abs(a - b) <= kSameSpeedRelative * std::max(std::abs(a), std::abs(b));
}

bool same_elevator(double a, double b) { return std::abs(a - b) <= kSameElevatorRad; }

std::string deg(double rad) { return fmt::format("{:g} deg", units::rad_to_deg(rad)); }

void check_run(const SectionRun& r, std::size_t i, const Locate& locate) {
  const auto fail = [&](std::optional<std::size_t> point, const std::string& problem,
                        const std::string& fix) {
    throw InputError(locate(i, point), fmt::format("run {}: {}", quoted_text(r.id), problem), fix);
  };
  if (r.id.empty()) fail(std::nullopt, "the run has no id", "give every run a unique id");
  const std::size_t n = r.alpha.size();
  if (r.cl.size() != n || r.cd.size() != n || r.cm.size() != n || r.ch.size() != n) {
    fail(std::nullopt, "alpha, Cl, Cd, Cm and Ch have different lengths",
         "give every alpha point one value of each coefficient");
  }
  if (n < 2) fail(std::nullopt, "fewer than two alpha points", "give each run a sweep");
  for (const double x : {r.speed, r.reynolds, r.elevator}) {
    if (!std::isfinite(x)) {
      fail(std::nullopt, "speed, Reynolds number or elevator is not finite", "write a number");
    }
  }
  if (!(r.speed > 0.0)) fail(std::nullopt, "tunnel speed is not positive", "fix the speed");
  for (std::size_t k = 0; k < n; ++k) {
    for (const double x : {r.alpha[k], r.cl[k], r.cd[k], r.cm[k], r.ch[k]}) {
      if (!std::isfinite(x)) {
        fail(k, "a value is NaN or infinite", "remove the point or give its measured value");
      }
    }
    if (k > 0 && !(r.alpha[k] > r.alpha[k - 1])) {
      fail(k,
           fmt::format("alpha {} does not increase from the previous point's {}", deg(r.alpha[k]),
                       deg(r.alpha[k - 1])),
           "sort the run by alpha and drop repeated points (average repeats first)");
    }
  }
}

std::string deflection_list(const std::vector<double>& rad) {
  std::string out;
  for (const double x : rad) {
    if (!out.empty()) out += ", ";
    out += fmt::format("{:g}", units::rad_to_deg(x));
  }
  return out += " deg";
}

// Within one facility, section and speed, each ice shape must cover every deflection
// another shape has: the 2-D to 3-D build interpolates across deflections per shape.
void check_deflections(const SectionDataSet& data, const Locate& locate) {
  const auto& runs = data.runs;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto in_group = [&](const SectionRun& o) {
      return o.facility == runs[i].facility && o.section == runs[i].section &&
             same_speed(o.speed, runs[i].speed);
    };
    const auto has = [&](double elevator) {
      for (const SectionRun& p : runs) {
        if (in_group(p) && p.ice == runs[i].ice && same_elevator(p.elevator, elevator)) {
          return true;
        }
      }
      return false;
    };
    std::vector<double> missing;
    const SectionRun* witness = nullptr;
    for (const SectionRun& o : runs) {
      if (!in_group(o) || o.ice == runs[i].ice || has(o.elevator)) continue;
      bool listed = false;
      for (const double m : missing) listed = listed || same_elevator(m, o.elevator);
      if (!listed) missing.push_back(o.elevator);
      witness = &o;
    }
    if (witness != nullptr) {
      throw InputError(
          locate(i, std::nullopt),
          fmt::format("missing deflections: ice {} of section {} at {:g} m/s has no run at "
                      "elevator {}, which other shapes have (e.g. ice {}, run {})",
                      quoted_text(runs[i].ice), quoted_text(runs[i].section), runs[i].speed,
                      deflection_list(missing), quoted_text(witness->ice),
                      quoted_text(witness->id)),
          "add the missing runs, or remove those deflections from the other shapes");
    }
  }
}

}  // namespace

void check_section_data(const SectionDataSet& data, const Locate& locate) {
  const auto& runs = data.runs;
  for (std::size_t i = 0; i < runs.size(); ++i) check_run(runs[i], i, locate);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      const SectionRun& a = runs[j];
      const SectionRun& b = runs[i];
      if (a.id == b.id) {
        throw InputError(locate(i, std::nullopt),
                         fmt::format("run id {} is used twice", quoted_text(b.id)),
                         "give every run a unique id");
      }
      if (a.facility == b.facility && a.section == b.section && a.ice == b.ice &&
          same_speed(a.speed, b.speed) && same_elevator(a.elevator, b.elevator)) {
        throw InputError(
            locate(i, std::nullopt),
            fmt::format("duplicate run: {} repeats the condition of run {} (section {}, "
                        "ice {}, {:g} m/s, elevator {})",
                        quoted_text(b.id), quoted_text(a.id), quoted_text(b.section),
                        quoted_text(b.ice), b.speed, deg(b.elevator)),
            "keep one run per condition (merge repeats into one sweep)");
      }
    }
  }
  check_deflections(data, locate);
}

}  // namespace tailsim::windtunnel_data
