#include "ActorNetwork.h"

#include "GruSequence.h"
#include "NetworkInit.h"

#include <torch/torch.h>

#include <limits>

namespace patrol {

ActorNetworkImpl::ActorNetworkImpl(int inputSize, const std::vector<int> &encoderLayers, int gruSize)
    : m_gruSize(gruSize)
{
    int in = inputSize;
    for (size_t k = 0; k < encoderLayers.size(); ++k) {
        auto fc = register_module("fc" + std::to_string(k + 1), torch::nn::Linear(in, encoderLayers[k]));
        normcInit(*fc, 1.0);
        m_encoder.push_back(fc);
        in = encoderLayers[k];
    }
    if (gruSize > 0) {
        m_gru = register_module("gru", torch::nn::GRU(torch::nn::GRUOptions(in, gruSize).num_layers(1).batch_first(true)));
        in = gruSize;
    }
    m_logits = register_module("logits", torch::nn::Linear(in, 9));
    normcInit(*m_logits, 0.01);
}

ActorOutput ActorNetworkImpl::forward(const torch::Tensor &obs, const torch::Tensor &hidden)
{
    auto x = obs;
    for (auto &fc : m_encoder)
        x = torch::tanh(fc->forward(x));
    ActorOutput out;
    if (m_gru) {
        auto h = hidden.defined() ? hidden : torch::zeros({1, obs.size(0), m_gruSize}, obs.options());
        auto sequence = runGruSequence(m_gru, x, h);
        x = sequence.outputs;
        out.hidden = sequence.last;
    }
    out.logits = m_logits->forward(x);
    return out;
}

torch::Tensor maskLogits(const torch::Tensor &logits, const torch::Tensor &mask)
{
    return logits + torch::clamp_min(torch::log(mask), -std::numeric_limits<float>::max());
}

} // namespace patrol
