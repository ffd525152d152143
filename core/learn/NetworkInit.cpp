#include "NetworkInit.h"

#include <torch/torch.h>

namespace patrol {

void normcInit(torch::nn::LinearImpl &layer, double scale)
{
    torch::NoGradGuard noGrad;
    auto w = torch::randn_like(layer.weight);
    w.mul_(scale / w.pow(2).sum(1, true).sqrt());
    layer.weight.copy_(w);
    if (layer.bias.defined())
        layer.bias.zero_();
}

} // namespace patrol
