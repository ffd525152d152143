#pragma once

#include "ModelShape.h"
#include "PolicyModel.h"
#include "Trainer.h"

#include <ATen/core/Tensor.h>

#include <cstdint>
#include <random>
#include <vector>

namespace torch::optim {
class Adam;
}

namespace patrol {

class Feedback;
struct RolloutBatch;

struct UpdateStats
{
    double policyLoss = 0, valueLoss = 0, entropy = 0, kl = 0, clipFraction = 0;
    int minibatches = 0; // evaluated
    int steps = 0;       // optimiser steps taken (fewer with klEarlyStop)
    bool nonFinite = false;
    bool canceled = false;
};

// The prepared training batch: sequences q = (e·N + i)·C + c of length L.
struct TrainingBatch
{
    at::Tensor obs; // normalised network input (PolicyModel::normalise)
    at::Tensor masks, actions, logpOld, logitsOld, advantages, returns, clipCentre, valid;
    at::Tensor time;          // [Q, L] t/T, only with criticTimeInput
    at::Tensor individualOld; // [Q, L] VDPPO: v_i,old (mixer input of the other agents)
    at::Tensor hidden;        // [Q, H] or undefined
    int64_t sequences = 0;
};

// One iteration's PPO update of model-spec §7 (VDPPO, IPPO, MAPPO): the rollout cut into
// sequences with GAE advantages (prepare), then the epochs of shuffled minibatches with the
// clipped surrogate, the adaptive KL penalty and the value loss (update). The Trainer owns the
// state; this borrows it for one iteration.
class PpoUpdate
{
public:
    PpoUpdate(const TrainerSettings &settings, const ModelShape &shape, int observationSize, PolicyModel &model,
              torch::optim::Adam &optimizer, std::mt19937_64 &shuffleRng)
        : settings(settings), shape(shape), observationSize(observationSize), model(model), optimizer(&optimizer),
          shuffleRng(shuffleRng)
    {
    }

    TrainingBatch prepare(const RolloutBatch &batch) const;
    // klCoeff: κ of this iteration; a cancel through feedback stops between minibatches.
    UpdateStats update(const TrainingBatch &b, int iteration, int totalIterations, double klCoeff, const Feedback *feedback);
    // One epoch's minibatches of sequence ids, in training order (§7.6): contiguous blocks of
    // minibatchSteps / L sequences in collection order, the block order reshuffled (or, with
    // shuffleSequences, a fresh permutation of all sequences cut into blocks); a remainder beyond
    // whole blocks is never trained on. Draws from the shuffle generator, as update does per epoch.
    std::vector<at::Tensor> epochMinibatches(int64_t sequences);

private:
    const TrainerSettings &settings;
    const ModelShape &shape;
    int observationSize;
    PolicyModel &model;
    torch::optim::Adam *optimizer;
    std::mt19937_64 &shuffleRng;
};

} // namespace patrol
