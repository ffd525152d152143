#pragma once

#include "LearnConfig.h"

#include <QJsonObject>

namespace patrol {

// The arithmetic of one training iteration of a config, counted from the network shapes (model-spec
// §7.2): the multiply-adds of the matrix products only (Linear layers, the GRU's two gate products,
// the QMIX bmm), which is where the time of the update goes. A Linear layer of in → out costs
// in·out per row forward, as much again for its weight gradient, and as much again for its input
// gradient unless its input is data (observations, the mixer's state), which needs none.
// Used by `patrol bench train` to put the measured rate beside what the hardware can do.
struct UpdateCost
{
    // Multiply-adds per agent-step, forward.
    double actorForward = 0;
    double criticForward = 0;
    double mixerForward = 0; // QMIX only (VDN sums), as the update runs it
    bool blockwiseMixerUpdate = false;
    // FLOPs (2 per multiply-add) per env step: rollout (actor forward), prepare (critic and mixer
    // forward of the old values), update (epochs × forward and backward of all three).
    double rolloutFlopsPerEnvStep = 0;
    double prepareFlopsPerEnvStep = 0;
    double updateFlopsPerEnvStep = 0;

    double flopsPerEnvStep() const { return rolloutFlopsPerEnvStep + prepareFlopsPerEnvStep + updateFlopsPerEnvStep; }
    QJsonObject toJson() const;

    // steps: T. The QMIX hypernetworks cost N·D·E(N+3) per agent-step in the direct form and
    // (3N − 2)·D·E(N+3)/N in the blockwise one (QMixer::forwardAllAgents), which prepare always
    // uses and the update uses when its minibatches hold whole episodes.
    static UpdateCost count(const LearnConfig &config, int agents, int observationSize, int steps = 50);
};

} // namespace patrol
