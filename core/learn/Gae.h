#pragma once

#include <ATen/core/Tensor.h>

namespace patrol {

struct GaeResult
{
    at::Tensor advantages; // [S, T]
    at::Tensor returns;    // [S, T] value targets G = A + V
};

// Generalised advantage estimation over complete trajectories (model-spec §7.4): rewards and
// values [S, T]; the step after T−1 is terminal (V = 0, no bootstrap).
// δ_t = r_t + γ V_{t+1} − V_t, A_t = Σ_k (γλ)^k δ_{t+k}, G_t = A_t + V_t. Computed in float64.
GaeResult computeGae(const at::Tensor &rewards, const at::Tensor &values, double gamma, double lambda);

// (A − mean) / max(std, 1e−4) over all entries (population std, as RLlib's numpy).
at::Tensor standardiseAdvantages(const at::Tensor &advantages);

} // namespace patrol
