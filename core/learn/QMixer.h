#pragma once

#include <torch/nn/module.h>
#include <torch/nn/modules/linear.h>

namespace patrol {

// The QMIX mixer of model-spec §7.2 (embedding E, default init). values [B, N] are ordered self
// first and state [B, N·D] is the agent-relative concatenation of the observations, so each agent
// gets its own Vtot. Non-negative weights (|·|) make Vtot monotonic in every value.
class QMixerImpl : public torch::nn::Module
{
public:
    QMixerImpl(int agents, int stateSize, int embedding);

    torch::Tensor forward(const torch::Tensor &values, const torch::Tensor &state); // → [B]

private:
    int m_agents;
    int m_embedding;
    torch::nn::Linear m_hyperW1{nullptr}, m_hyperB1{nullptr}, m_hyperWf{nullptr};
    torch::nn::Linear m_v1{nullptr}, m_v2{nullptr};
};
TORCH_MODULE(QMixer);

} // namespace patrol
