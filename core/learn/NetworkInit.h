#pragma once

#include <torch/nn/modules/linear.h>

namespace patrol {

// model-spec §7.2 `normc(s)`: weights drawn from N(0,1), each output unit's row rescaled to L2
// norm `scale`; bias 0. Uses libtorch's default generator (seeded by the trainer).
void normcInit(torch::nn::LinearImpl &layer, double scale);

} // namespace patrol
