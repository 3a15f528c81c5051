#pragma once
// Seeded random streams (docs/design.md §8). Every random draw in neuroevo comes from an Rng that is either passed in
// explicitly or derived from (run seed, keys...) with `stream`, so a result depends only on the config and the seed,
// never on the thread count or on the order in which parallel work finishes.
//
// The generator is xoshiro256** seeded through SplitMix64; the distributions are written out here (not taken from
// <random>) so that a seed gives the same numbers with any standard library.
#include <array>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string_view>

namespace neuroevo {

class Rng {
 public:
  using result_type = std::uint64_t;

  explicit Rng(std::uint64_t seed = 0);

  // An independent stream for (seed, keys...): e.g. stream(seed, {tag("points"), generation, index}).
  static Rng stream(std::uint64_t seed, std::initializer_list<std::uint64_t> keys);

  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }
  result_type operator()() { return next(); }
  std::uint64_t next();

  // Uniform in [0, 1) with 53 random bits.
  double uniform();
  // Uniform in [lo, hi).
  double uniform(double lo, double hi);
  // Uniform integer in [0, n), n > 0 (Lemire's unbiased multiply-shift).
  std::uint64_t below(std::uint64_t n);
  // Uniform integer in [lo, hi] inclusive.
  std::int64_t between(std::int64_t lo, std::int64_t hi);
  // True with probability p.
  bool bernoulli(double p);
  // Standard normal (Marsaglia polar method).
  double normal();
  double normal(double mean, double stddev) { return mean + stddev * normal(); }

  // Full generator state, for checkpoints of algorithms that keep a generator across generations.
  std::array<std::uint64_t, 4> state() const { return s_; }
  void set_state(const std::array<std::uint64_t, 4>& s) { s_ = s; }

 private:
  std::array<std::uint64_t, 4> s_{};
};

// A stable 64-bit key for a string tag (FNV-1a), for use in Rng::stream keys.
constexpr std::uint64_t tag(std::string_view s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (char c : s) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

}  // namespace neuroevo
