#pragma once

#include <ATen/core/Tensor.h>

namespace patrol {

// QMIX's mixing step of model-spec §7.2 on the hypernetworks' outputs:
//   Vtot = Σ_j ELU(b1_j + Σ_n v_n·|W1_nj|)·|Wf_j| + v2·ReLU(V1) + c2
// hyper [B, E·(N+3)] holds W1 (N rows of E), b1, Wf and V(s)'s hidden layer V1; values [B, N];
// v2Weight [1, E] and v2Bias [1] are V(s)'s output layer. Returns Vtot [B].
// Forward and backward each make one pass over a row (libtorch's composition of |·|, the
// products, ELU, ReLU and their backwards takes a dozen passes over the [B, E·(N+3)] tensor,
// which at the paper's sizes is most of the update's time outside the matrix products).
// Its gradients are those of the composition: |x|' = sgn(x) (0 at 0), ReLU' = 0 at 0.
at::Tensor qmixHead(const at::Tensor &hyper, const at::Tensor &values, const at::Tensor &v2Weight,
                    const at::Tensor &v2Bias);

} // namespace patrol
