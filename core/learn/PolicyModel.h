#pragma once

#include "ActorNetwork.h"
#include "CriticNetwork.h"
#include "LearnConfig.h"
#include "ModelShape.h"
#include "QMixer.h"

#include <torch/nn/module.h>

#include <vector>

namespace patrol {

// All trainable parameters of one run: the shared actor, the critic (individual, or central for
// MAPPO) and the QMIX mixer (VDPPO with qmix only), plus the fixed observation scaling.
class PolicyModelImpl : public torch::nn::Module
{
public:
    PolicyModelImpl(const LearnConfig &config, const ModelShape &shape);

    // Raw float32 observations [..., D] → network input (identity unless normaliseObservations).
    torch::Tensor normalise(const torch::Tensor &obs) const;

    // Actor over sequences of raw observations [S, T, D].
    ActorOutput actor(const torch::Tensor &obs, const torch::Tensor &hidden = {});
    // Individual critic on raw [..., D] (VDPPO, IPPO) or central critic on raw [..., N·D] (MAPPO,
    // agent order 0..N−1). `timeFraction` [...] = t/T is required with criticTimeInput, ignored otherwise.
    torch::Tensor value(const torch::Tensor &obs, const torch::Tensor &timeFraction = {});
    // Vtot for values [B, N] (self first) and raw agent-relative states [B, N·D]; VDN sums (state unused, may be undefined).
    torch::Tensor mix(const torch::Tensor &values, const torch::Tensor &state);

    // The same on inputs already passed through normalise() (the trainer normalises a batch once
    // per iteration instead of once per minibatch and epoch).
    ActorOutput actorNormalised(const torch::Tensor &input, const torch::Tensor &hidden = {});
    torch::Tensor valueNormalised(const torch::Tensor &input, const torch::Tensor &timeFraction = {});
    torch::Tensor mixNormalised(const torch::Tensor &values, const torch::Tensor &stateInput);
    // Every agent's Vtot of one env step (QMixer::forwardAllAgents): values [B, N, N] (row i self
    // first for agent i), observations [B, N, D] already normalised, agents 0..N−1 → [B, N].
    torch::Tensor mixAllAgentsNormalised(const torch::Tensor &values, const torch::Tensor &observations);

    // The two sides that share no parameters: the actor, and the critic with the mixer.
    std::vector<torch::Tensor> actorParameters() const { return m_actor->parameters(); }
    std::vector<torch::Tensor> criticSideParameters() const;

    bool hasMixer() const { return m_algorithm == LearnAlgorithm::Vdppo; }
    bool criticTimeInput() const { return m_criticTime; }
    bool hasQmix() const { return static_cast<bool>(m_mixer); } // VDN needs no state
    const ModelShape &shape() const { return m_shape; }
    int gruSize() const { return m_actor->gruSize(); }

private:
    LearnAlgorithm m_algorithm;
    ValueMixer m_mixerKind;
    ModelShape m_shape;
    bool m_normalise = false;
    bool m_criticTime = false;
    torch::Tensor m_isPosition; // [D] bool
    torch::Tensor m_logScale;   // [D]
    ActorNetwork m_actor{nullptr};
    CriticNetwork m_critic{nullptr};
    QMixer m_mixer{nullptr};
};
TORCH_MODULE(PolicyModel);

} // namespace patrol
