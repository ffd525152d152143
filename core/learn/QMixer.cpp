#include "QMixer.h"

#include "QMixHead.h"

#include <torch/torch.h>

#include <vector>

namespace patrol {

QMixerImpl::QMixerImpl(int agents, int stateSize, int embedding)
    : m_agents(agents), m_embedding(embedding), m_stateSize(stateSize)
{
    m_hyperW1 = register_module("hyper_w1", torch::nn::Linear(stateSize, embedding * agents));
    m_hyperB1 = register_module("hyper_b1", torch::nn::Linear(stateSize, embedding));
    m_hyperWf = register_module("hyper_wf", torch::nn::Linear(stateSize, embedding));
    m_v1 = register_module("v1", torch::nn::Linear(stateSize, embedding));
    m_v2 = register_module("v2", torch::nn::Linear(embedding, 1));
}

torch::Tensor QMixerImpl::stackedWeightsTransposed() const
{
    // One copy per forward (about a million floats for the paper on Mesa), against products of
    // thousands of rows; gradients flow back into the four Linear weights through it.
    return torch::cat({m_hyperW1->weight, m_hyperB1->weight, m_hyperWf->weight, m_v1->weight}, 0).t().contiguous();
}

torch::Tensor QMixerImpl::stackedBias() const
{
    return torch::cat({m_hyperW1->bias, m_hyperB1->bias, m_hyperWf->bias, m_v1->bias}, 0);
}

torch::Tensor QMixerImpl::mixHyper(const torch::Tensor &hyper, const torch::Tensor &values)
{
    return qmixHead(hyper, values, m_v2->weight, m_v2->bias);
}

torch::Tensor QMixerImpl::forward(const torch::Tensor &values, const torch::Tensor &state)
{
    return mixHyper(torch::addmm(stackedBias(), state, stackedWeightsTransposed()), values);
}

torch::Tensor QMixerImpl::forwardAllAgents(const torch::Tensor &values, const torch::Tensor &observations)
{
    const auto b = observations.size(0);
    const int64_t n = m_agents, d = observations.size(2);
    TORCH_CHECK(n * d == m_stateSize && observations.size(1) == n, "QMixer::forwardAllAgents: observations must be [B, N, D]");
    const auto weights = stackedWeightsTransposed(); // [N·D, F]
    // One split, not a narrow per use: each narrow's backward writes a zero tensor of the whole
    // [N·D, F] weights, where the split's gathers its N block gradients once.
    const auto blocks = weights.split(d, 0);
    auto block = [&](int64_t slot) { return blocks[static_cast<size_t>(slot)]; };
    // Agent i's hypernetwork input is obs_i·W_0 + Σ_{k ≤ i} obs_{k−1}·W_k + Σ_{k > i} obs_k·W_k.
    // Written as R_i + obs_i·W_0 with R_0 = Σ_{k ≥ 1} obs_k·W_k (one product over N − 1 blocks)
    // and R_i = R_{i−1} + (obs_{i−1} − obs_i)·W_i, each agent's input costs one block product more
    // than the last, and is mixed as soon as it is made: no [B, N, F] tensor is ever stacked.
    auto running = torch::addmm(stackedBias(), observations.narrow(1, 1, n - 1).reshape({b, (n - 1) * d}), weights.narrow(0, d, (n - 1) * d));
    std::vector<torch::Tensor> totals;
    totals.reserve(static_cast<size_t>(n));
    for (int64_t i = 0; i < n; ++i) {
        if (i > 0)
            running.addmm_(observations.select(1, i - 1) - observations.select(1, i), block(i)); // addmm does not keep its input
        totals.push_back(mixHyper(torch::addmm(running, observations.select(1, i), block(0)), values.select(1, i)));
    }
    return torch::stack(totals, 1);
}

} // namespace patrol
