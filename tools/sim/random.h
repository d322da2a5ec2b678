// The simulator's generator: xoshiro256** with chained SplitMix64 seeding, from tools/poses/prng.h
// (the one home of the tools' PRNGs). The simulator promises identical frames from identical
// seeds, so this choice is part of its output and must not change.
#pragma once

#include "prng.h"

#include <cstdint>

namespace chromocap::sim {

using prng::mixSeed;
using prng::splitMix64;

class Rng : public prng::Xoshiro256StarStar {
 public:
  explicit Rng(std::uint64_t seed) : Xoshiro256StarStar(seed, prng::Seeding::kChainedSplitMix) {}
};

}  // namespace chromocap::sim
