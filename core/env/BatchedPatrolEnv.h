#pragma once

#include "PatrolGraph.h"
#include "ScenarioConfig.h"

#include <cstdint>
#include <random>
#include <vector>

namespace patrol {

// Caller-owned output buffers of reset() and step(). Any pointer may be null (that output is then
// skipped). Shapes are row-major and contiguous:
//   observations  float32 [E, N, D]  the obs part only (§3.1), D = observationSize()
//   masks         float32 [E, N, 9]  the action mask of each agent's node (§1.7), 0.0f / 1.0f
//   rewards       double  [E, N]     the cooperative reward R_i of the step (§4.2); not written by reset
struct EnvBuffers
{
    float *observations = nullptr;
    float *masks = nullptr;
    double *rewards = nullptr;
};

// E parallel patrol episodes × N agents on one PatrolGraph, stepped in lock-step (model-spec §2–4).
//
// Usage (E episodes at a time, all of length T = config.steps):
//
//     PatrolGraph graph(CellTable::readJsonl(path), config.skipEdgesTowardNodeZero);
//     BatchedPatrolEnv env(graph, config, E, baseSeed);          // validates config (PatrolError)
//     std::vector<float> obs(E * N * env.observationSize()), masks(E * N * 9);
//     std::vector<double> rewards(E * N);
//     std::vector<int32_t> actions(E * N);
//     EnvBuffers out{obs.data(), masks.data(), rewards.data()};
//     for (int64_t first = 0; first < S; first += E) {           // S episodes in rounds of E
//         env.reset(first, out);                                 // slot e plays episode first + e
//         while (!env.done()) {
//             policy.act(PolicyInput::fromEnv(env, obs.data(), masks.data()), actions.data());
//             env.step(actions.data(), out);                     // actions [E, N], codes 0..8
//         }
//     }                                                          // slots >= S - first: ignore
//
// Seeding: every slot owns a std::mt19937_64 re-seeded on reset with episodeSeed(baseSeed, k) for
// its global episode index k = first + e (EpisodeSeed.h: SplitMix64), used for random/hybrid
// starts and handed to stochastic policies (rng(slot)). Episode k is therefore the same whatever E
// is, as long as policies draw only from their own episode's generator, in agent order; different
// base seeds share no episodes.
//
// Arithmetic is IEEE double in the spec's order; observations are exact small integers written as
// float. A masked action (no target) leaves the agent where it is: no move, no visit (§2.3).
// Steps allocate nothing.
class BatchedPatrolEnv
{
public:
    BatchedPatrolEnv(const PatrolGraph &graph, const ScenarioConfig &config, int episodes, uint64_t baseSeed = 1);
    // Exploring starts, for training (LearnConfig::exploringStarts): with the best start, each agent
    // of the episodes reset from now on starts with this probability on a zone node drawn from its
    // episode's generator instead of its best-start node. 0 (the default) draws nothing, so the
    // best start stays the reference's.
    void setExploringStarts(double probability) { m_exploringStarts = probability; }

    const PatrolGraph &graph() const { return *m_graph; }
    const ScenarioConfig &config() const { return m_config; }
    int batchSize() const { return m_episodes; }     // E
    int agents() const { return m_agents; }          // N
    int observationSize() const { return m_obsSize; } // D
    int stepCount() const { return m_t; }            // t, 0 after reset
    bool done() const { return m_t >= m_config.steps; }
    uint64_t baseSeed() const { return m_baseSeed; }

    // Starts episodes firstEpisode .. firstEpisode+E-1 in slots 0..E-1 with the config's start mode,
    // and writes the start observations and masks.
    void reset(int64_t firstEpisode, const EnvBuffers &out);
    // Same with given start nodes [E, N] (node ids 0..M-1; any node, zone or not). Throws PatrolError
    // for an id out of range.
    void resetWithStarts(int64_t firstEpisode, const int32_t *startNodes, const EnvBuffers &out);
    // Advances every episode by one step: actions [E, N], direction codes 0..8 (PatrolError otherwise,
    // or when done()).
    void step(const int32_t *actions, const EnvBuffers &out);
    // Rewrites the current observations and masks (e.g. into another buffer).
    void writeObservations(const EnvBuffers &out) const;

    // State, all row-major.
    const int32_t *positions() const { return m_pos.data(); }                 // [E, N] node ids
    const int32_t *visits(int slot) const { return m_vis.data() + static_cast<size_t>(slot) * m_nodes; } // [M]
    int64_t episodeIndex(int slot) const { return m_episodeIndex[static_cast<size_t>(slot)]; }
    std::mt19937_64 &rng(int slot) { return m_rngs[static_cast<size_t>(slot)]; }
    std::mt19937_64 *rngs() { return m_rngs.data(); }                          // [E]

    // Reward terms of the last step, [E, N] unless noted (the teaching view shows them):
    const double *individualRewards() const { return m_individual.data(); }   // R'_i
    const double *rewardRatios() const { return m_ratio.data(); }             // (est/vis)/η, 0 off zone
    const double *explorationBonuses() const { return m_bonus.data(); }       // 0, α or α⁺
    const double *lowInterestPenalties() const { return m_penalty.data(); }   // 0 or ν/2; ν itself off zone
    const double *cooperativeSums() const { return m_sum.data(); }            // [E] Σ_j R'_j, left to right
    const uint8_t *moved() const { return m_moved.data(); }                   // [E, N] 0 = masked, no move

private:
    void placeAgents(int slot);
    void arrive(int slot, int node);
    void writeSlot(int slot, const EnvBuffers &out) const;
    void resetSlotState(int slot, int64_t episode);

    const PatrolGraph *m_graph;
    ScenarioConfig m_config;
    int m_episodes;
    int m_agents;
    int m_nodes;
    int m_obsSize;
    int m_t = 0;
    uint64_t m_baseSeed;
    double m_alphaPlus;
    double m_halfNu;

    // Per-episode value grids, north-up, padded by max(L, 0): crimes and visits box values of
    // every grid position, updated on each arrival, so a box is a copy of 2L+1 row segments.
    int m_pad = 0;
    int m_gridRows = 0, m_gridCols = 0, m_gridSize = 0;
    std::vector<float> m_crimesTemplate, m_visitsTemplate; // [gridSize] at vis = 0
    std::vector<int32_t> m_nodeGridIndex;                  // [M]
    std::vector<float> m_crimesGrid, m_visitsGrid;         // [E, gridSize]

    std::vector<int32_t> m_vis;        // [E, M]
    std::vector<int32_t> m_pos;        // [E, N]
    std::vector<uint8_t> m_moved;      // [E, N]
    std::vector<int64_t> m_episodeIndex;
    std::vector<std::mt19937_64> m_rngs;
    std::vector<double> m_individual, m_ratio, m_bonus, m_penalty, m_sum;
    std::vector<int> m_scratch;        // hybrid draw
    double m_exploringStarts = 0;      // best start: probability of a random start per agent
};

} // namespace patrol
