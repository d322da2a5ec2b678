// The tools' deterministic pseudo-random generators. The standard library's distributions are
// not specified bit for bit (std::normal_distribution differs between libstdc++ and libc++), and
// the simulator, the test sequences and the database builder promise identical output from
// identical seeds, so they draw from these instead.
//
// Two generators, two seedings and several ways of drawing are kept because each caller's frames,
// sequences and database files were made with one particular combination, and merging any two
// would change what a seed produces. They are named for what they compute; pick by name.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace chromocap::prng {

inline constexpr std::uint64_t kGoldenGamma = 0x9E3779B97F4A7C15ull;

// The SplitMix64 output (Steele, Lea, Flood 2014) for state x: x advanced by the golden gamma,
// then mixed. A good 64-bit mixer, also used on its own to derive seeds.
constexpr std::uint64_t splitMix64(std::uint64_t x) {
  x += kGoldenGamma;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// An independent seed for stream `b` (a frame index, a purpose) of a run seeded with `a`.
constexpr std::uint64_t mixSeed(std::uint64_t a, std::uint64_t b) {
  return splitMix64(a ^ splitMix64(b + 0x632BE59BD9B4E019ull));
}

// SplitMix64 as a generator: the state walks by the golden gamma and each state is mixed.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}

  std::uint64_t next() {
    const std::uint64_t result = splitMix64(state_);
    state_ += kGoldenGamma;
    return result;
  }
  // next() % n for n >= 1; the modulo bias is below n / 2^64.
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(next() % n); }
  // Uniform float in [0, 1) from the top 24 bits of one draw.
  float uniform24() { return static_cast<float>(next() >> 40) / static_cast<float>(1ull << 24); }
  // Standard normal by Box-Muller in float arithmetic from two uniform24() draws (the first kept
  // away from 0); the sine half of the pair is dropped.
  float gaussian24() {
    const float u1 = std::max(uniform24(), 1e-7f), u2 = uniform24();
    return std::sqrt(-2.0f * std::log(u1)) * std::cos(6.2831853f * u2);
  }

 private:
  std::uint64_t state_;
};

// How a Xoshiro256StarStar turns one 64-bit seed into its four state words.
enum class Seeding {
  kSplitMixStream,   // the words are four SplitMix64(seed).next() draws (Vigna's recommendation)
  kChainedSplitMix,  // word k + 1 = splitMix64(word k), word 0 = splitMix64(seed)
};

// xoshiro256** (Blackman, Vigna 2018).
class Xoshiro256StarStar {
 public:
  Xoshiro256StarStar(std::uint64_t seed, Seeding seeding) {
    SplitMix64 stream(seed);
    std::uint64_t chained = seed;
    for (std::uint64_t& word : s_) {
      if (seeding == Seeding::kSplitMixStream) {
        word = stream.next();
      } else {
        chained = splitMix64(chained);
        word = chained;
      }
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
  // Uniform integer in [lo, hi] (hi >= lo) by the modulo of one draw; its bias is below 2^-32
  // for spans of an int.
  int uniformInt(int lo, int hi) {
    const auto span = static_cast<std::uint64_t>(static_cast<std::int64_t>(hi) - lo + 1);
    return lo + static_cast<int>(next() % span);
  }
  // 0 .. n - 1 (n >= 1) by scaling uniform(): floor(uniform() * n), kept below n.
  int belowScaled(int n) { return std::min(n - 1, static_cast<int>(uniform() * n)); }

  // Standard normal by the Box-Muller transform in double; the second value of each pair is kept
  // for the next call.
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

}  // namespace chromocap::prng
