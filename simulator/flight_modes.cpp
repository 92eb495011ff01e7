#include "simulator/flight_modes.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace tailsim::simulator {
namespace {

// Positions in the linear state vector (linearization.h).
constexpr int kU = 0, kV = 1, kW = 2, kP = 3, kQ = 4, kR = 5, kPhi = 6, kTheta = 7, kLag = 8;

enum class Axis { longitudinal, lateral, lag };

struct Root {
  std::complex<double> lambda;
  Axis axis;
};

Axis axis_of(const Eigen::Matrix<std::complex<double>, kLinearStates, 1>& x, double airspeed) {
  const double lon = std::abs(x(kU)) / airspeed + std::abs(x(kW)) / airspeed + std::abs(x(kQ)) +
                     std::abs(x(kTheta));
  const double lat =
      std::abs(x(kV)) / airspeed + std::abs(x(kP)) + std::abs(x(kR)) + std::abs(x(kPhi));
  const double lag = std::abs(x(kLag));
  if (lag > lon && lag > lat) return Axis::lag;
  return lon >= lat ? Axis::longitudinal : Axis::lateral;
}

FlightMode describe(std::string name, std::complex<double> l) {
  FlightMode m;
  m.name = std::move(name);
  m.eigenvalue = l;
  m.oscillatory = l.imag() != 0.0;
  m.stable = l.real() < 0.0;
  if (m.oscillatory) {
    m.frequency = std::abs(l);
    m.damping = -l.real() / m.frequency;
    m.period = 2.0 * std::numbers::pi / l.imag();
  }
  m.time_constant = l.real() != 0.0 ? -1.0 / l.real() : INFINITY;
  m.time_to_half_or_double = l.real() != 0.0 ? std::log(2.0) / std::abs(l.real()) : INFINITY;
  return m;
}

}  // namespace

std::vector<FlightMode> flight_modes(const Eigen::Matrix<double, kLinearStates, kLinearStates>& a,
                                     double airspeed) {
  const Eigen::EigenSolver<Eigen::Matrix<double, kLinearStates, kLinearStates>> eig(a, true);
  // A pair's imaginary parts are exact negatives; a root is real when Im is rounding.
  const double scale = std::max(1.0, a.cwiseAbs().maxCoeff());
  std::vector<Root> roots;
  for (int i = 0; i < kLinearStates; ++i) {
    std::complex<double> l = eig.eigenvalues()(i);
    if (l.imag() < 0.0 && std::abs(l.imag()) > 1e-12 * scale) continue;  // the pair's twin
    if (std::abs(l.imag()) <= 1e-12 * scale) l = {l.real(), 0.0};
    roots.push_back({l, axis_of(eig.eigenvectors().col(i), airspeed)});
  }
  const auto faster = [](const Root& x, const Root& y) {
    if (std::abs(x.lambda) != std::abs(y.lambda)) return std::abs(x.lambda) > std::abs(y.lambda);
    return x.lambda.real() < y.lambda.real();
  };
  std::sort(roots.begin(), roots.end(), faster);

  std::vector<FlightMode> lon, lat, lag;
  int lon_oscillations = 0, lat_oscillations = 0;
  std::vector<const Root*> lat_real;
  for (const Root& r : roots) {
    const bool osc = r.lambda.imag() != 0.0;
    switch (r.axis) {
      case Axis::longitudinal:
        if (osc) {
          const int n = lon_oscillations++;
          lon.push_back(describe(n == 0   ? "short period"
                                 : n == 1 ? "phugoid"
                                          : "longitudinal oscillation",
                                 r.lambda));
        } else
          lon.push_back(describe("longitudinal aperiodic", r.lambda));
        break;
      case Axis::lateral:
        if (osc)
          lat.push_back(
              describe(lat_oscillations++ == 0 ? "Dutch roll" : "lateral oscillation", r.lambda));
        else
          lat_real.push_back(&r);
        break;
      case Axis::lag:
        lag.push_back(describe(osc ? "downwash lag (oscillatory)" : "downwash lag", r.lambda));
        break;
    }
  }
  // Real lateral roots, fastest first: roll, (any others), spiral.
  for (std::size_t i = 0; i < lat_real.size(); ++i) {
    const char* name = i == 0 ? "roll" : i + 1 == lat_real.size() ? "spiral" : "lateral aperiodic";
    lat.push_back(describe(name, lat_real[i]->lambda));
  }
  std::vector<FlightMode> out = std::move(lon);
  out.insert(out.end(), lat.begin(), lat.end());
  out.insert(out.end(), lag.begin(), lag.end());
  return out;
}

}  // namespace tailsim::simulator
