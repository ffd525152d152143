#pragma once

#include <torch/nn/module.h>
#include <torch/nn/modules/linear.h>

#include <vector>

namespace patrol {

// Feed-forward critic (model-spec §7.2): input → tanh layers (normc 1.0) → 1 (normc 0.01).
// VDPPO/IPPO feed one observation (D); MAPPO's central critic feeds all N in agent order (N·D).
class CriticNetworkImpl : public torch::nn::Module
{
public:
    CriticNetworkImpl(int inputSize, const std::vector<int> &layers);

    // x [..., inputSize] → [...]
    torch::Tensor forward(const torch::Tensor &x);

private:
    std::vector<torch::nn::Linear> m_layers;
    torch::nn::Linear m_out{nullptr};
};
TORCH_MODULE(CriticNetwork);

} // namespace patrol
