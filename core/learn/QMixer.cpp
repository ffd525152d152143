#include "QMixer.h"

#include <torch/torch.h>

namespace patrol {

QMixerImpl::QMixerImpl(int agents, int stateSize, int embedding)
    : m_agents(agents), m_embedding(embedding)
{
    m_hyperW1 = register_module("hyper_w1", torch::nn::Linear(stateSize, embedding * agents));
    m_hyperB1 = register_module("hyper_b1", torch::nn::Linear(stateSize, embedding));
    m_hyperWf = register_module("hyper_wf", torch::nn::Linear(stateSize, embedding));
    m_v1 = register_module("v1", torch::nn::Linear(stateSize, embedding));
    m_v2 = register_module("v2", torch::nn::Linear(embedding, 1));
}

torch::Tensor QMixerImpl::forward(const torch::Tensor &values, const torch::Tensor &state)
{
    const auto b = values.size(0);
    auto w1 = torch::abs(m_hyperW1->forward(state)).view({b, m_agents, m_embedding});
    auto b1 = m_hyperB1->forward(state).view({b, 1, m_embedding});
    auto hid = torch::elu(torch::bmm(values.view({b, 1, m_agents}), w1) + b1);
    auto wf = torch::abs(m_hyperWf->forward(state)).view({b, m_embedding, 1});
    auto v = m_v2->forward(torch::relu(m_v1->forward(state))).view({b, 1, 1});
    return (torch::bmm(hid, wf) + v).view({b});
}

} // namespace patrol
