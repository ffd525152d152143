#pragma once

#include <torch/nn/module.h>
#include <torch/nn/modules/container/modulelist.h>
#include <torch/nn/modules/linear.h>
#include <torch/nn/modules/rnn.h>

#include <vector>

namespace patrol {

struct ActorOutput
{
    torch::Tensor logits; // [S, T, 9] unmasked
    torch::Tensor hidden; // [1, S, H] after the last step (undefined without a GRU)
};

// The shared actor of model-spec §7.2: tanh encoder → GRU (optional) → 9 logits; normc init for
// the linear layers, libtorch's default for the GRU. The GRU runs over whole sequences.
class ActorNetworkImpl : public torch::nn::Module
{
public:
    ActorNetworkImpl(int inputSize, const std::vector<int> &encoderLayers, int gruSize);

    // obs [S, T, D]; hidden [1, S, H] or undefined (zero state).
    ActorOutput forward(const torch::Tensor &obs, const torch::Tensor &hidden = {});

    int gruSize() const { return m_gruSize; }

private:
    std::vector<torch::nn::Linear> m_encoder;
    torch::nn::GRU m_gru{nullptr};
    torch::nn::Linear m_logits{nullptr};
    int m_gruSize = 0;
};
TORCH_MODULE(ActorNetwork);

// Masked logits (§3.5): logits + max(ln mask, −3.4028235e38). Masked actions get probability 0.
torch::Tensor maskLogits(const torch::Tensor &logits, const torch::Tensor &mask);

} // namespace patrol
