#pragma once
/// A smoothed value of a noisy record's first sample, the way SIDPAC (`xsmep`, Morelli;
/// Klein & Morelli, "Aircraft System Identification", AIAA 2006) takes the initial state
/// of its data-compatibility run: samples 1, 2, 3 (0-based) are low-pass filtered with a
/// one-sided (forward-looking) FIR filter, and the least-squares line through the three
/// filtered values is extrapolated back to sample 0. The first sample itself never enters,
/// which helps when it is the noisiest.
///
/// The filter is an ideal low-pass with a raised-cosine roll-off from f to f + Delta,
/// Delta = pi / (M dt) Hz (SIDPAC's transition width; M = half the record, rounded), whose
/// impulse response is
///   h(t) = [sin(2 pi f t) + sin(2 pi (f + Delta) t)] / (2 pi t (1 - (2 Delta t)^2)),
/// sampled at t = k dt, k = 0..M, folded onto one side (h(0) once, 2 h(k) for k >= 1) and
/// normalised to unit gain at zero frequency. A one-sided filter leads the signal, so a
/// record that starts on a slope is offset by slope x (the weights' first moment): that is
/// SIDPAC's value, kept on purpose (check --setup sidpac reproduces SIDPAC's run).

#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

namespace tailsim::estimation {

/// Fewest samples end-point smoothing takes: samples 1..3 and M = round(N/2 - 0.1) after them.
inline constexpr std::size_t kEndPointMinSamples = 8;

/// Weights of the one-sided filter, w[0] = h(0), w[k] = 2 h(k) (k = 1..M), summing to 1;
/// M = round(samples / 2 - 0.1) as SIDPAC's. Throws InputError naming `channel` for a
/// non-positive dt or cut-off, or fewer than kEndPointMinSamples samples.
std::vector<double> end_point_filter(std::size_t samples, double dt, double cutoff_hz,
                                     std::string_view channel = "signal");

/// The smoothed first sample of `x` (sampled every dt s) with a low-pass cut-off of
/// cutoff_hz. Same errors as end_point_filter.
double smoothed_first_sample(std::span<const double> x, double dt, double cutoff_hz,
                             std::string_view channel = "signal");

}  // namespace tailsim::estimation
