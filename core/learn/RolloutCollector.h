#pragma once

#include "env/BatchedPatrolEnv.h"
#include "PolicyModel.h"

#include <ATen/core/Tensor.h>

namespace patrol {

class Feedback;

// One iteration's complete episodes, laid out per agent trajectory: row r = e·N + i (episodes in
// order, agents within an episode), T = 50 steps.
struct RolloutBatch
{
    at::Tensor observations; // [E·N, T, D] float32, raw (what the env wrote)
    at::Tensor masks;        // [E·N, T, 9] float32
    at::Tensor actions;      // [E·N, T] int64
    at::Tensor logProbs;     // [E·N, T] float32, log π_old(a)
    at::Tensor logits;       // [E·N, T, 9] float32, masked logits of π_old
    at::Tensor rewards;      // [E·N, T] float64, cooperative R_i
    at::Tensor chunkHidden;  // [E·N, C, H] GRU state at the start of every training chunk (undefined without GRU)
    at::Tensor episodeRewards; // [E] float64, Σ_t Σ_i R_i
    bool complete = false;   // false when canceled part-way
};

// Runs the BatchedPatrolEnv (E parallel episodes) with the actor. The env writes observations,
// masks and rewards straight into preallocated tensors ([T+1, E, N, ·], via data_ptr), and actions
// are drawn from each episode's own generator in row order, so an episode depends only on its index.
class RolloutCollector
{
public:
    RolloutCollector(const PatrolGraph &graph, const ScenarioConfig &scenario, int episodes, uint64_t baseSeed);

    int episodes() const { return m_env.batchSize(); }
    int agents() const { return m_env.agents(); }
    int observationSize() const { return m_env.observationSize(); }
    int steps() const { return m_env.config().steps; }

    // Plays episodes firstEpisode .. firstEpisode+E−1. `sequenceLength` fixes where chunk hidden
    // states are recorded (t = 0, L, 2L, …).
    RolloutBatch collect(PolicyModel &model, int64_t firstEpisode, int sequenceLength, const Feedback *feedback = nullptr);
    // The best start's exploring-start probability for the episodes collected from now on.
    void setExploringStarts(double probability) { m_env.setExploringStarts(probability); }

private:
    BatchedPatrolEnv m_env;
    at::Tensor m_obs;     // [T+1, E, N, D]
    at::Tensor m_masks;   // [T+1, E, N, 9]
    at::Tensor m_rewards; // [T, E, N] float64
    at::Tensor m_actions; // [T, E, N] int32
    at::Tensor m_logits;  // [T, E·N, 9]
    at::Tensor m_logp;    // [T, E·N]
};

} // namespace patrol
