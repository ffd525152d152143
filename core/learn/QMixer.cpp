#include "QMixer.h"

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
    const auto b = values.size(0);
    const int64_t n = m_agents, e = m_embedding;
    auto w1 = torch::abs(hyper.narrow(1, 0, n * e)).view({b, n, e});
    auto b1 = hyper.narrow(1, n * e, e).view({b, 1, e});
    auto hid = torch::elu(torch::bmm(values.view({b, 1, n}), w1) + b1);
    auto wf = torch::abs(hyper.narrow(1, n * e + e, e)).reshape({b, e, 1});
    auto v = m_v2->forward(torch::relu(hyper.narrow(1, n * e + 2 * e, e))).view({b, 1, 1});
    return (torch::bmm(hid, wf) + v).view({b});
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
    const auto f = weights.size(1);
    auto block = [&](int64_t slot) { return weights.narrow(0, slot * d, d); };
    // Slot 0: obs_i for agent i.
    auto hyper = torch::mm(observations.reshape({b * n, d}), block(0)).view({b, n, f});
    if (n > 1) {
        // Slot k ≥ 1: obs_{k−1}·block_k (agents i ≥ k) and obs_k·block_k (agents i < k).
        std::vector<torch::Tensor> lower, upper;
        for (int64_t k = 1; k < n; ++k) {
            auto pair = torch::mm(observations.narrow(1, k - 1, 2).reshape({b * 2, d}), block(k)).view({b, 2, f});
            lower.push_back(pair.select(1, 0));
            upper.push_back(pair.select(1, 1));
        }
        // Agent i adds Σ_{k ≤ i} lower_k (a prefix sum) and Σ_{k > i} upper_k (a suffix sum).
        auto zero = torch::zeros({b, 1, f}, hyper.options());
        auto prefix = torch::cat({zero, torch::stack(lower, 1).cumsum(1)}, 1);
        auto suffix = torch::cat({torch::stack(upper, 1).flip({1}).cumsum(1).flip({1}), zero}, 1);
        hyper = hyper + prefix + suffix;
    }
    hyper = hyper + stackedBias();
    return mixHyper(hyper.view({b * n, f}), values.reshape({b * n, n})).view({b, n});
}

} // namespace patrol
