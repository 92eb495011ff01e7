#pragma once
/// Random numbers of one Monte Carlo sample, counter-based: the stream of sample i of seed
/// S is a SplitMix64 sequence started from a hash of (S, i), so sample i draws the same
/// numbers whichever thread or MPI rank runs it and whatever ran before. Uniforms are the
/// top 53 bits; normals are Box-Muller (the cosine branch) of two uniforms, computed here
/// rather than by <random>'s distributions, whose algorithms the standard leaves open.

#include <cmath>
#include <cstdint>

namespace tailsim::workflows {

class SampleRandom {
 public:
  SampleRandom(std::uint64_t seed, std::uint64_t sample)
      : state_(mix(mix(seed) ^ (sample * 0xD1B54A32D192ED03ULL + 0x8CB92BA72F3D8DD7ULL))) {}

  std::uint64_t next() {
    state_ += 0x9E3779B97F4A7C15ULL;
    return mix(state_);
  }
  /// In (0, 1): never 0, so a logarithm of it is finite.
  double uniform() { return (static_cast<double>(next() >> 11) + 0.5) * 0x1.0p-53; }
  double normal() {
    const double u1 = uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

 private:
  static std::uint64_t mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  std::uint64_t state_;
};

}  // namespace tailsim::workflows
