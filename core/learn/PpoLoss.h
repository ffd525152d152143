#pragma once

#include <ATen/core/Tensor.h>

namespace patrol {

// The terms of the PPO loss of model-spec §7.5, as free functions over tensors so that the update
// and the tests use the same rule. All means run over the valid steps: (x·valid).sum() / valid.sum().

struct PolicyLossTerms
{
    at::Tensor surrogateLoss; // mean of −min(A·ratio, A·clip(ratio, 1 ± clip))
    at::Tensor kl;            // mean KL(π_old ‖ π_new), categorical over the masked logits
    at::Tensor entropy;       // mean entropy of π_new
    at::Tensor entropyPerStep; // [S, L] entropy of π_new (for the first-step coefficient)
    at::Tensor ratio;         // [S, L] π_new(a) / π_old(a)
    at::Tensor loss;          // surrogateLoss + klCoeff·kl − entropyCoeff·entropy
};

// maskedLogits [S, L, 9]: the new policy's logits after maskLogits; actions [S, L] int64;
// logpOld [S, L] = log π_old(a); logitsOld [S, L, 9]: the rollout's masked logits; advantages and
// valid [S, L]. clip is PPO's ε (0.3), klCoeff the adaptive κ of this iteration.
PolicyLossTerms policyLoss(const at::Tensor &maskedLogits, const at::Tensor &actions, const at::Tensor &logpOld,
                           const at::Tensor &logitsOld, const at::Tensor &advantages, const at::Tensor &valid, double clip,
                           double klCoeff, double entropyCoeff);

// mean( max( (v − G)², (c + clip(v − c, −valueClip, valueClip) − G)² ) ): predicted v, targets G and
// clip centres c [S, L]. VDPPO centres the clip on the old individual value (§7.5 [QUIRK]), IPPO and
// MAPPO on the old value of the critic they train.
at::Tensor clippedValueLoss(const at::Tensor &predicted, const at::Tensor &returns, const at::Tensor &centre,
                            double valueClip, const at::Tensor &valid);

// The adaptive KL coefficient of §7.6 [RLlib] after an iteration whose minibatch-mean KLs average
// meanKl: ×1.5 above 2·target, ×0.5 below target/2, unchanged otherwise.
double adaptKlCoefficient(double klCoeff, double meanKl, double klTarget);

} // namespace patrol
