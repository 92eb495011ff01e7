#include "estimation/force_moment_coefficients.h"

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "core/input_error.h"
#include "estimation/smoothing.h"

namespace tailsim::estimation {
namespace {

using flight_data::Maneuver;

// A per-sample quantity: the channel when the maneuver has it, else a constant.
class Series {
 public:
  Series(const Maneuver& m, std::string_view name, std::optional<double> fallback,
         std::string_view fix) {
    if (m.has(name)) {
      values_ = m.values(name);
    } else if (fallback) {
      constant_ = *fallback;
    } else {
      throw InputError({.file = m.metadata().source_file, .channel = std::string(name)},
                       std::string("maneuver '")
                           .append(m.metadata().maneuver_id)
                           .append("' has no channel '")
                           .append(name)
                           .append("'"),
                       std::string(fix));
    }
  }
  double operator[](std::size_t i) const { return values_.empty() ? constant_ : values_[i]; }

 private:
  std::span<const double> values_;
  double constant_ = 0.0;
};

std::vector<double> rate_derivative(const Maneuver& m, std::string_view rate,
                                    std::string_view derivative, bool differentiate) {
  if (!differentiate && m.has(derivative)) {
    const auto v = m.values(derivative);
    return {v.begin(), v.end()};
  }
  return fourier_smooth(m.values(rate), m.sample_interval_s(), rate).signal.derivative;
}

}  // namespace

ForceMomentCoefficients force_moment_coefficients(const Maneuver& m,
                                                  const CoefficientOptions& options) {
  const auto& md = m.metadata();
  const auto mp = md.mass_properties;
  const auto geometry = md.reference_geometry;
  const auto from_mass = [&](double flight_data::MassProperties::*field) {
    return mp ? std::optional<double>((*mp).*field) : std::nullopt;
  };
  const auto from_geometry = [&](double flight_data::ReferenceGeometry::*field) {
    return geometry ? std::optional<double>((*geometry).*field) : std::nullopt;
  };
  constexpr std::string_view kMassFix =
      "add the channel, or mass and inertia metadata (e.g. '# mass_slug: 339.3')";
  constexpr std::string_view kGeometryFix =
      "add the channel, or reference geometry metadata (e.g. '# S_ft2: 422.48')";
  const Series mass(m, "mass", from_mass(&flight_data::MassProperties::mass_kg), kMassFix);
  const Series ixx(m, "Ixx", from_mass(&flight_data::MassProperties::ixx_kg_m2), kMassFix);
  const Series iyy(m, "Iyy", from_mass(&flight_data::MassProperties::iyy_kg_m2), kMassFix);
  const Series izz(m, "Izz", from_mass(&flight_data::MassProperties::izz_kg_m2), kMassFix);
  const Series ixz(m, "Ixz", from_mass(&flight_data::MassProperties::ixz_kg_m2), kMassFix);
  const Series area(m, "S", from_geometry(&flight_data::ReferenceGeometry::area_m2), kGeometryFix);
  const Series span(m, "b", from_geometry(&flight_data::ReferenceGeometry::span_m), kGeometryFix);
  const Series chord(m, "cbar", from_geometry(&flight_data::ReferenceGeometry::chord_m),
                     kGeometryFix);
  std::vector<double> qbar;
  if (m.has("qbar")) {
    const auto v = m.values("qbar");
    qbar.assign(v.begin(), v.end());
  } else {
    const auto rho = m.values("rho");
    const auto airspeed = m.values("V");
    qbar.resize(m.samples());
    for (std::size_t i = 0; i < qbar.size(); ++i)
      qbar[i] = 0.5 * rho[i] * airspeed[i] * airspeed[i];
  }
  const auto ax = m.values("ax"), ay = m.values("ay"), az = m.values("az");
  const auto p = m.values("p"), q = m.values("q"), r = m.values("r");

  ForceMomentCoefficients c;
  c.rate_derivatives_measured =
      !options.differentiate_rates && m.has("pdot") && m.has("qdot") && m.has("rdot");
  const bool differentiate = !c.rate_derivatives_measured;
  const auto pdot = rate_derivative(m, "p", "pdot", differentiate);
  const auto qdot = rate_derivative(m, "q", "qdot", differentiate);
  const auto rdot = rate_derivative(m, "r", "rdot", differentiate);

  const std::size_t n = m.samples();
  for (auto* v : {&c.CX, &c.CY, &c.CZ, &c.Cl, &c.Cm, &c.Cn}) v->resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double qs = qbar[i] * area[i];
    if (!(qs > 0.0)) {
      throw InputError({.file = md.source_file, .channel = "qbar", .sample = i},
                       "dynamic pressure times reference area is not positive",
                       "check the qbar (or rho and V) channel and the reference area");
    }
    c.CX[i] = mass[i] * ax[i] / qs;
    c.CY[i] = mass[i] * ay[i] / qs;
    c.CZ[i] = mass[i] * az[i] / qs;
    c.Cl[i] =
        (ixx[i] * pdot[i] - ixz[i] * (rdot[i] + p[i] * q[i]) + (izz[i] - iyy[i]) * q[i] * r[i]) /
        (qs * span[i]);
    c.Cm[i] = (iyy[i] * qdot[i] + (ixx[i] - izz[i]) * p[i] * r[i] +
               ixz[i] * (p[i] * p[i] - r[i] * r[i])) /
              (qs * chord[i]);
    c.Cn[i] =
        (izz[i] * rdot[i] - ixz[i] * (pdot[i] - q[i] * r[i]) + (iyy[i] - ixx[i]) * p[i] * q[i]) /
        (qs * span[i]);
  }
  return c;
}

}  // namespace tailsim::estimation
