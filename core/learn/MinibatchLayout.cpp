#include "MinibatchLayout.h"

#include <algorithm>

namespace patrol {

namespace {

int trainingSequenceLength(const LearnConfig &config, int episodeLength)
{
    return std::max(1, std::min(config.effectiveSequenceLength(), episodeLength));
}

} // namespace

int chunksPerTrajectory(const LearnConfig &config, int episodeLength)
{
    const int l = trainingSequenceLength(config, episodeLength);
    return (episodeLength + l - 1) / l;
}

long long sequencesPerMinibatch(const LearnConfig &config, int agents, int episodeLength)
{
    const long long sequences = static_cast<long long>(config.episodesPerIteration) * agents * chunksPerTrajectory(config, episodeLength);
    return std::clamp<long long>(config.effectiveMinibatchSteps(episodeLength) / trainingSequenceLength(config, episodeLength), 1,
                                 std::max(1LL, sequences));
}

bool minibatchesHoldWholeEpisodes(const LearnConfig &config, int agents, int episodeLength)
{
    const long long episode = static_cast<long long>(agents) * chunksPerTrajectory(config, episodeLength);
    return !config.shuffleSequences && sequencesPerMinibatch(config, agents, episodeLength) % episode == 0;
}

} // namespace patrol
