#pragma once

#include <torch/nn/modules/rnn.h>

namespace patrol {

struct GruSequenceOutput
{
    torch::Tensor outputs; // [S, T, H] the hidden state after every step
    torch::Tensor last;    // [1, S, H] after the last step
};

// A one-layer, batch-first torch::nn::GRU run over whole sequences with its own weights and
// libtorch's equations (gates r, z, n), equal to gru->forward(x, h0) up to rounding. Why not
// gru->forward: libtorch's CPU backward differentiates the GRU step by step, one hidden-weight
// gradient product of only S rows per step, and accumulates them through transposed views. Here
// the input gates of all steps are one product, the backward keeps every step's gate gradients,
// and the hidden weights' gradient is one product over all S·T rows at the end.
// x [S, T, In], h0 [1, S, H].
GruSequenceOutput runGruSequence(const torch::nn::GRU &gru, const torch::Tensor &x, const torch::Tensor &h0);

} // namespace patrol
