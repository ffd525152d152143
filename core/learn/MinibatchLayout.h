#pragma once

#include "LearnConfig.h"

namespace patrol {

// The update's minibatch layout (model-spec §7.6) for N agents and episodes of T steps, shared by
// PpoUpdate and UpdateCost: C training sequences per agent trajectory (T / L rounded up),
// minibatchSteps / L sequences per minibatch (at least 1, at most the iteration's E·N·C), and
// whether every minibatch is whole episodes (contiguous blocks, no shuffleSequences, N·C dividing
// the block: the paper with N = 2, 5 or 10), where the mixer runs blockwise.
int chunksPerTrajectory(const LearnConfig &config, int episodeLength);
long long sequencesPerMinibatch(const LearnConfig &config, int agents, int episodeLength);
bool minibatchesHoldWholeEpisodes(const LearnConfig &config, int agents, int episodeLength);

} // namespace patrol
