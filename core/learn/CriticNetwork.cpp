#include "CriticNetwork.h"

#include "NetworkInit.h"

#include <torch/torch.h>

namespace patrol {

CriticNetworkImpl::CriticNetworkImpl(int inputSize, const std::vector<int> &layers)
{
    int in = inputSize;
    for (size_t k = 0; k < layers.size(); ++k) {
        auto fc = register_module("fc" + std::to_string(k + 1), torch::nn::Linear(in, layers[k]));
        normcInit(*fc, 1.0);
        m_layers.push_back(fc);
        in = layers[k];
    }
    m_out = register_module("value", torch::nn::Linear(in, 1));
    normcInit(*m_out, 0.01);
}

torch::Tensor CriticNetworkImpl::forward(const torch::Tensor &x)
{
    auto y = x;
    for (auto &fc : m_layers)
        y = torch::tanh(fc->forward(y));
    return m_out->forward(y).squeeze(-1);
}

} // namespace patrol
