// A small, portable PRNG for the simulator. The standard library's distributions are not
// specified bit for bit (std::normal_distribution differs between libstdc++ and libc++), and
// the simulator promises identical frames from identical seeds, so it brings its own.
#pragma once

#include <cmath>
#include <cstdint>

namespace chromocap::sim {

// SplitMix64 (Steele, Lea, Flood 2014): a good 64-bit mixer, used to seed and to derive
// independent streams from (seed, frame index, purpose).
constexpr std::uint64_t splitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

constexpr std::uint64_t mixSeed(std::uint64_t a, std::uint64_t b) {
  return splitMix64(a ^ splitMix64(b + 0x632BE59BD9B4E019ull));
}

// xoshiro256** (Blackman, Vigna 2018).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) {
    std::uint64_t x = seed;
    for (auto& word : s_) {
      x = splitMix64(x);
      word = x;
    }
  }

  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  float uniform(float lo, float hi) { return lo + (hi - lo) * static_cast<float>(uniform()); }
  // Uniform integer in [lo, hi] (hi >= lo); the bias of the modulo is below 2^-32 here.
  int uniformInt(int lo, int hi) {
    const auto span = static_cast<std::uint64_t>(static_cast<std::int64_t>(hi) - lo + 1);
    return lo + static_cast<int>(next() % span);
  }

  // Standard normal by the Box-Muller transform; the second value of each pair is kept.
  float gaussian() {
    if (hasSpare_) {
      hasSpare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - uniform();  // (0, 1]: log is finite
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double a = 6.283185307179586 * u2;
    spare_ = static_cast<float>(r * std::sin(a));
    hasSpare_ = true;
    return static_cast<float>(r * std::cos(a));
  }

 private:
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4]{};
  float spare_ = 0.0f;
  bool hasSpare_ = false;
};

}  // namespace chromocap::sim
