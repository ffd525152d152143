#pragma once

#include <torch/nn/module.h>
#include <torch/nn/modules/linear.h>

namespace patrol {

// The QMIX mixer of model-spec §7.2 (embedding E, default init). Non-negative weights (|·|) make
// Vtot monotonic in every value. The four hypernetworks on the state (W1, b1, Wf and V's first
// layer) run as one product with their weights stacked and stored transposed ([N·D, E·(N+3)]):
// x·W on a row-major W is the fast layout of the BLAS here, x·Wᵀ (Linear's) the slow one.
class QMixerImpl : public torch::nn::Module
{
public:
    QMixerImpl(int agents, int stateSize, int embedding);

    // values [B, N] ordered self first, state [B, N·D] the agent-relative concatenation of the
    // observations → Vtot [B].
    torch::Tensor forward(const torch::Tensor &values, const torch::Tensor &state);

    // Every agent's Vtot of one env step at once: observations [B, N, D] of agents 0..N−1, values
    // [B, N, N] with row i agent i's self-first values → [B, N], Vtot^(i) with state
    // s^(i) = (obs_i, obs_j for j ≠ i ascending). Equal to forward() on the N states (up to rounding),
    // but the states are permutations of the same N observations: slot 0 of s^(i) holds obs_i, and
    // slot k ≥ 1 holds obs_{k−1} (agents i ≥ k) or obs_k (agents i < k), so the hypernetwork product
    // splits into 3N − 2 distinct block products of D columns instead of N² (N = 5: 13 of 25).
    torch::Tensor forwardAllAgents(const torch::Tensor &values, const torch::Tensor &observations);

private:
    torch::Tensor stackedWeightsTransposed() const; // [N·D, E·(N+3)]
    torch::Tensor stackedBias() const;              // [E·(N+3)]
    // Vtot [B] from the hypernetworks' outputs [B, E·(N+3)] and values [B, N].
    torch::Tensor mixHyper(const torch::Tensor &hyper, const torch::Tensor &values);

    int m_agents;
    int m_embedding;
    int m_stateSize;
    torch::nn::Linear m_hyperW1{nullptr}, m_hyperB1{nullptr}, m_hyperWf{nullptr};
    torch::nn::Linear m_v1{nullptr}, m_v2{nullptr};
};
TORCH_MODULE(QMixer);

} // namespace patrol
