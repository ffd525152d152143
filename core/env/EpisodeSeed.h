#pragma once

#include <cstdint>

namespace patrol {

// The seed of episode k's generator (std::mt19937_64) in a run seeded `seed`: output k of a
// SplitMix64 stream (Steele, Lea, Flood 2014; the seeder of xoshiro) whose state starts at the
// SplitMix64 mix of `seed`. Every episode of every run draws from here, so an episode depends only on
// (seed, k), and runs with different seeds share no episodes (`seed + k` made seeds 1 and 2 share
// 99 of 100).
constexpr uint64_t kSplitMix64Gamma = 0x9e3779b97f4a7c15ULL;

// SplitMix64's output function of a state (a bijection of 64-bit words).
constexpr uint64_t splitMix64(uint64_t state)
{
    uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

constexpr uint64_t episodeSeed(uint64_t seed, uint64_t episode)
{
    const uint64_t start = splitMix64(seed + kSplitMix64Gamma); // the stream's first output for state `seed`
    return splitMix64(start + (episode + 1) * kSplitMix64Gamma);
}

} // namespace patrol
