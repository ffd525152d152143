#include "GruSequence.h"

#include <torch/torch.h>

namespace patrol {

namespace {

using torch::Tensor;
using torch::autograd::AutogradContext;
using torch::autograd::variable_list;

// The recurrence on precomputed input gates: xGates [S, T, 3H] = x·W_ihᵀ + b_ih.
class GruRecurrence : public torch::autograd::Function<GruRecurrence>
{
public:
    static variable_list forward(AutogradContext *ctx, const Tensor &xGates, const Tensor &h0, const Tensor &wHh,
                                 const Tensor &bHh)
    {
        const auto s = xGates.size(0), t = xGates.size(1), h = wHh.size(1);
        auto outputs = torch::empty({s, t, h}, xGates.options());
        auto rz = torch::empty({s, t, 2 * h}, xGates.options());  // r and z after the sigmoid
        auto n = torch::empty({s, t, h}, xGates.options());       // n after the tanh
        auto hiddenN = torch::empty({s, t, h}, xGates.options()); // W_hn·h + b_hn
        const auto wHhT = wHh.t();
        Tensor state = h0;
        for (int64_t k = 0; k < t; ++k) {
            const auto gates = torch::addmm(bHh, state, wHhT); // [S, 3H]
            const auto x = xGates.select(1, k);
            auto rzK = rz.select(1, k);
            torch::sigmoid_out(rzK, x.narrow(1, 0, 2 * h) + gates.narrow(1, 0, 2 * h));
            const auto r = rzK.narrow(1, 0, h), z = rzK.narrow(1, h, h);
            auto hiddenNK = hiddenN.select(1, k);
            hiddenNK.copy_(gates.narrow(1, 2 * h, h));
            auto nK = n.select(1, k);
            torch::tanh_out(nK, torch::addcmul(x.narrow(1, 2 * h, h), r, hiddenNK));
            auto next = outputs.select(1, k);
            torch::addcmul_out(next, nK, z, state - nK); // (1 − z)·n + z·h
            state = next;
        }
        ctx->save_for_backward({h0, wHh, outputs, rz, n, hiddenN});
        // The last state is a copy: a Function's outputs should not be views of one another.
        return {outputs, state.unsqueeze(0).clone()};
    }

    static variable_list backward(AutogradContext *ctx, variable_list grads)
    {
        const auto saved = ctx->get_saved_variables();
        const auto &h0 = saved[0], &wHh = saved[1], &outputs = saved[2], &rz = saved[3], &n = saved[4],
                   &hiddenN = saved[5];
        const auto s = outputs.size(0), t = outputs.size(1), h = outputs.size(2);
        auto xGrad = torch::empty({s, t, 3 * h}, outputs.options());
        auto hiddenGrad = torch::empty({s, t, 3 * h}, outputs.options());
        Tensor state = grads[1].defined() ? grads[1].squeeze(0) : torch::zeros({s, h}, outputs.options());
        for (int64_t k = t - 1; k >= 0; --k) {
            const auto g = grads[0].defined() ? state + grads[0].select(1, k) : state;
            const auto previous = k > 0 ? outputs.select(1, k - 1) : h0;
            const auto rzK = rz.select(1, k);
            const auto r = rzK.narrow(1, 0, h), z = rzK.narrow(1, h, h);
            const auto nK = n.select(1, k);
            auto xK = xGrad.select(1, k), hK = hiddenGrad.select(1, k);
            auto dN = xK.narrow(1, 2 * h, h); // through the tanh: g·(1 − z)·(1 − n²)
            torch::mul_out(dN, g * (1 - z), 1 - nK * nK);
            auto dR = xK.narrow(1, 0, h); // dN·(W_hn·h + b_hn) through the sigmoid
            torch::mul_out(dR, dN * hiddenN.select(1, k), r * (1 - r));
            auto dZ = xK.narrow(1, h, h); // g·(h − n) through the sigmoid
            torch::mul_out(dZ, g * (previous - nK), z * (1 - z));
            hK.narrow(1, 0, 2 * h).copy_(xK.narrow(1, 0, 2 * h));
            auto dHiddenN = hK.narrow(1, 2 * h, h);
            torch::mul_out(dHiddenN, dN, r);
            state = torch::addmm(g * z, hK, wHh); // the direct path z·g plus the gates' W_hh
        }
        const auto previous = torch::cat({h0.unsqueeze(1), outputs.narrow(1, 0, t - 1)}, 1).reshape({s * t, h});
        const auto flatHidden = hiddenGrad.reshape({s * t, 3 * h});
        return {xGrad, state.unsqueeze(0), torch::mm(flatHidden.t(), previous), flatHidden.sum(0)};
    }
};

} // namespace

GruSequenceOutput runGruSequence(const torch::nn::GRU &gru, const Tensor &x, const Tensor &h0)
{
    TORCH_CHECK(gru->options.num_layers() == 1 && gru->options.batch_first() && !gru->options.bidirectional(),
                "runGruSequence: a one-layer, batch-first, one-way GRU");
    const auto parameters = gru->named_parameters();
    const Tensor wIh = parameters["weight_ih_l0"], wHh = parameters["weight_hh_l0"];
    const Tensor bIh = parameters["bias_ih_l0"], bHh = parameters["bias_hh_l0"];
    const auto s = x.size(0), t = x.size(1);
    const auto xGates = torch::addmm(bIh, x.reshape({s * t, x.size(2)}), wIh.t()).view({s, t, wIh.size(0)});
    auto out = GruRecurrence::apply(xGates, h0.squeeze(0), wHh, bHh);
    return {out[0], out[1]};
}

} // namespace patrol
