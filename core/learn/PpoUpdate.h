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

// One minibatch's loss terms, each the mean over its valid steps (entropyTerm: the entropy bonus
// with the first-step coefficient, as subtracted from the loss).
struct MinibatchTerms
{
    double policy = 0, kl = 0, value = 0, entropy = 0, entropyTerm = 0, clipFraction = 0;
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
    // Back-propagates one minibatch's loss (sequence ids) into the parameters' gradients, in chunks
    // of at most chunkSteps agent-steps (whole episodes where the minibatches hold them; 0: one
    // chunk). The sum is the whole minibatch's gradient up to rounding: the chunks keep the
    // mixer's [rows, E·(N+3)] tensors in cache, where the paper's 25,000-row minibatches do not.
    MinibatchTerms accumulateGradients(const TrainingBatch &b, const at::Tensor &ids, double klCoeff, double entropyCoeff,
                                       double firstStepEntropyCoeff, int64_t chunkSteps);

    // The chunk size of update(), measured on the paper preset (minibatches of 25,000 agent-steps):
    // 246–261 env-steps/s with chunks of 12,500, 224–227 with 5,000, 175–194 unchunked.
    static constexpr int64_t kGradientChunkSteps = 12500;

private:
    std::vector<at::Tensor> gradientChunks(const at::Tensor &ids, int sequenceLength, int64_t chunkSteps) const;

    const TrainerSettings &settings;
    const ModelShape &shape;
    int observationSize;
    PolicyModel &model;
    torch::optim::Adam *optimizer;
    std::mt19937_64 &shuffleRng;
};

} // namespace patrol
