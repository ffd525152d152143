#include "PatrolPolicy.h"

#include "BatchedPatrolEnv.h"

namespace patrol {

PolicyInput PolicyInput::fromEnv(BatchedPatrolEnv &env, const float *observations, const float *masks)
{
    PolicyInput in;
    in.observations = observations;
    in.masks = masks;
    in.rows = env.batchSize() * env.agents();
    in.observationSize = env.observationSize();
    in.agentsPerEpisode = env.agents();
    in.episodeRngs = env.rngs();
    return in;
}

} // namespace patrol
