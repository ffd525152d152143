#pragma once

#include <QString>

#include <cstdint>
#include <random>

namespace patrol {

class BatchedPatrolEnv;

// One batched policy call: B = E·N rows, row b = agent (b % N) of episode slot (b / N).
struct PolicyInput
{
    const float *observations = nullptr; // [B, D] the obs part (§3.1)
    const float *masks = nullptr;        // [B, 9] 0.0f / 1.0f
    int rows = 0;                        // B
    int observationSize = 0;             // D
    int agentsPerEpisode = 1;            // N
    // [B / N] one generator per episode slot (BatchedPatrolEnv::rngs()); may be null for
    // deterministic policies. A stochastic policy draws from its row's episode generator, rows in
    // order, so that episodes do not depend on the batch size.
    std::mt19937_64 *episodeRngs = nullptr;

    static PolicyInput fromEnv(BatchedPatrolEnv &env, const float *observations, const float *masks);
};

// The common batched policy interface (greedy, random, trained networks). Torch-free.
class PatrolPolicy
{
public:
    virtual ~PatrolPolicy() = default;
    virtual QString name() const = 0;
    // True when act() never draws random numbers (the greedy): one episode from a fixed start
    // then says everything (the evaluation reports entropy 0.00 for it, like the paper).
    virtual bool isDeterministic() const = 0;
    // Called after every reset, before the first act() of new episodes (recurrent policies clear
    // their hidden state here). rows = E·N.
    virtual void beginEpisodes(int rows) { (void)rows; }
    // Writes one direction code 0..8 per row into actionsOut [B].
    virtual void act(const PolicyInput &input, int32_t *actionsOut) = 0;
};

} // namespace patrol
