#pragma once
/// The random number generator every environment owns: xoshiro256** seeded through splitmix64.
/// Small, fast, copyable (so `Env::clone` copies the stream position), and identical on every
/// platform, unlike the distributions of <random>.

#include <cstdint>

namespace ilpo::envs {

class Rng {
 public:
  explicit Rng(uint64_t seed = 0) { reseed(seed); }

  void reseed(uint64_t seed) {
    for (uint64_t& word : state_) word = splitmix64(seed);
  }

  uint64_t next_u64() {
    const uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  /// Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  double uniform(double low, double high) { return low + (high - low) * uniform(); }
  /// Uniform integer in [0, n), 0 < n < 2^31 (Lemire's multiply-shift on 32 random bits; the
  /// bias, below n / 2^32, is negligible for action counts).
  int uniform_int(int n) {
    return static_cast<int>(((next_u64() >> 32) * static_cast<uint64_t>(n)) >> 32);
  }
  bool bernoulli(double p) { return uniform() < p; }

 private:
  static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static uint64_t splitmix64(uint64_t& x) {
    uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  uint64_t state_[4];
};

}  // namespace ilpo::envs

namespace ilpo::envs {

/// Independent seed streams from one run seed (training env, evaluation envs, exploration...):
/// a splitmix64 hash of (seed, stream), so streams never overlap by accident of arithmetic.
inline uint64_t derive_seed(uint64_t seed, uint64_t stream) {
  uint64_t z =
      seed * 0x9e3779b97f4a7c15ULL + stream * 0xd1b54a32d192ed03ULL + 0x632be59bd9b4e019ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return (z ^ (z >> 31)) >> 1;  // keep it below 2^63 so it prints the same in every language
}

}  // namespace ilpo::envs
