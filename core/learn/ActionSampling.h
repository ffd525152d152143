#pragma once

#include <cstdint>
#include <random>

namespace patrol {

// Draws one action from a 9-way categorical `probs` with one 53-bit uniform of `rng`; actions with
// mask 0 are skipped outright, so they are never chosen whatever their probability.
int32_t sampleAction(const float *probs, const float *mask, std::mt19937_64 &rng);

// The available action of highest probability (lowest code on ties).
int32_t greedyAction(const float *probs, const float *mask);

} // namespace patrol
