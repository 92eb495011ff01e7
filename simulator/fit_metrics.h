#pragma once
/// How well a simulated history matches a measured one (replay validation). Theil's
/// inequality coefficient is H. Theil's (Economic Forecasts and Policy, 1961). With
/// e = s - m over the n samples:
///   rms      sqrt(mean(e^2)), in the channel's SI unit
///   theil_u  sqrt(mean(e^2)) / (sqrt(mean(s^2)) + sqrt(mean(m^2))), in [0, 1]: 0 is a
///            perfect match, 1 the worst (s = -k m or one of them zero); NaN if both are 0
///   corr     Pearson's correlation of s and m; NaN if either is constant
///   peak_error        max |e|, and peak_error_time the time of its first occurrence (s)
///   peak_time_shift   t(simulated peak) - t(measured peak), s. The measured peak is the
///                     largest excursion from the initial value, |m - m[0]|; the simulated
///                     peak the largest excursion of s - s[0] in the same direction within
///                     1 s of it (a doublet's two lobes are alike: the other lobe is not
///                     the same peak). Both found on the series averaged over +-0.05 s,
///                     and timed by the vertex of the least-squares parabola through the
///                     samples within 0.2 s, so that sensor noise on a rounded top does not
///                     move the peak by samples.
///   peak_value_error  s(simulated peak) - m(measured peak), the same peaks (unaveraged)
///   trim_error        mean(e) over the first second (t < t[0] + 1 s), the part of the
///                     record before a flight-test input starts: the trim offset
/// (Hiltner 1998 §6.1 judges a replay by trim alpha, peak alpha and the peak's timing.)
#include <span>

namespace tailsim::simulator {

struct FitMetrics {
  double rms = 0.0;
  double theil_u = 0.0;
  double correlation = 0.0;
  double peak_error = 0.0;
  double peak_error_time = 0.0;
  double peak_time_shift = 0.0;
  double peak_value_error = 0.0;
  double trim_error = 0.0;
};

/// Throws std::invalid_argument unless the three spans have the same length >= 1.
FitMetrics fit_metrics(std::span<const double> time, std::span<const double> measured,
                       std::span<const double> simulated);

}  // namespace tailsim::simulator
