#include "PpoLoss.h"

#include <torch/torch.h>

namespace patrol {

PolicyLossTerms policyLoss(const at::Tensor &maskedLogits, const at::Tensor &actions, const at::Tensor &logpOld,
                           const at::Tensor &logitsOld, const at::Tensor &advantages, const at::Tensor &valid, double clip,
                           double klCoeff, double entropyCoeff)
{
    const auto count = valid.sum();
    auto mean = [&](const torch::Tensor &x) { return (x * valid).sum() / count; };
    const auto eps = static_cast<float>(clip);
    auto logp = torch::log_softmax(maskedLogits, -1);
    auto logpA = logp.gather(-1, actions.unsqueeze(-1)).squeeze(-1);
    PolicyLossTerms t;
    t.ratio = torch::exp(logpA - logpOld);
    auto surrogate = torch::min(advantages * t.ratio, advantages * torch::clamp(t.ratio, 1.0f - eps, 1.0f + eps));
    auto oldLogp = torch::log_softmax(logitsOld, -1);
    // Masked actions have π_old = 0 and π_new = 0: their terms are 0 · (huge − huge) = 0.
    auto kl = (oldLogp.exp() * (oldLogp - logp)).sum(-1);
    t.entropyPerStep = -(logp.exp() * logp).sum(-1);
    t.surrogateLoss = mean(-surrogate);
    t.kl = mean(kl);
    t.entropy = mean(t.entropyPerStep);
    t.loss = t.surrogateLoss + klCoeff * t.kl - entropyCoeff * t.entropy;
    return t;
}

at::Tensor clippedValueLoss(const at::Tensor &predicted, const at::Tensor &returns, const at::Tensor &centre,
                            double valueClip, const at::Tensor &valid)
{
    auto unclipped = (predicted - returns).pow(2);
    auto clipped = (centre + torch::clamp(predicted - centre, -valueClip, valueClip) - returns).pow(2);
    return (torch::max(unclipped, clipped) * valid).sum() / valid.sum();
}

double adaptKlCoefficient(double klCoeff, double meanKl, double klTarget)
{
    if (meanKl > 2.0 * klTarget)
        return klCoeff * 1.5;
    if (meanKl < 0.5 * klTarget)
        return klCoeff * 0.5;
    return klCoeff;
}

} // namespace patrol
