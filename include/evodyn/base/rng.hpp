#pragma once
// Random numbers that are the same on every machine and standard library: the
// generator (xoshiro256**) and every distribution are written out here, because
// std:: distributions differ between implementations and results must be
// bit-identical across threads, processes and machines.
#include <array>
#include <cstdint>

namespace evodyn {

// SplitMix64 finaliser: a bijective mixer used to derive independent seeds.
constexpr std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Seed of the random stream of one evaluation: a pure function of where it sits
// in the run, so any worker (thread or process) draws the same numbers for it.
constexpr std::uint64_t stream_seed(std::uint64_t run_seed, std::uint64_t generation,
                                    std::uint64_t index) {
  return mix64(mix64(mix64(run_seed) ^ generation) ^ index);
}

// Seed of draw k of whatever a seed draws outside a run (replays' walks, analyses' walks,
// re-scoring draws), so that `evodyn replay`'s walk k and `evodyn analyze gait`'s walk k are one walk.
constexpr std::uint64_t draw_seed(std::uint64_t seed, std::uint64_t k) { return stream_seed(seed, 0, k); }

class Rng {
 public:
  using result_type = std::uint64_t;
  explicit Rng(std::uint64_t seed = 1) { reseed(seed); }

  void reseed(std::uint64_t seed) {
    for (auto& word : state_) word = seed = mix64(seed);
  }

  std::uint64_t next() {
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }
  std::uint64_t operator()() { return next(); }
  static constexpr std::uint64_t min() { return 0; }
  static constexpr std::uint64_t max() { return ~std::uint64_t{0}; }

  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [0, n), unbiased (Lemire's method).
  std::uint64_t below(std::uint64_t n);
  bool bit() { return (next() >> 63) != 0; }
  // Standard normal (Marsaglia polar method; the spare value is discarded to keep
  // the state a plain array).
  double normal();

  const std::array<std::uint64_t, 4>& state() const { return state_; }
  void set_state(const std::array<std::uint64_t, 4>& s) { state_ = s; }

 private:
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::array<std::uint64_t, 4> state_{};
};

}  // namespace evodyn
