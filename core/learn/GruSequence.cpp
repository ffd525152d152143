#include "GruSequence.h"

#include <torch/torch.h>

namespace patrol {

namespace {

using torch::Tensor;
using torch::autograd::AutogradContext;
using torch::autograd::variable_list;

// The elementwise kernels are plain loops that GCC vectorises, with an AVX2 clone picked at load
// time (Debian's baseline is SSE2). Tensors are row-major with a row stride each (a step k of an
// [S, T, ·] tensor is S rows T·width apart).
#define PATROL_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))

// One step of the backward: from g = dL/dh_k (the carried state gradient plus the output's), the
// gates' gradients dR, dZ, dN (into xGrad's row, as the input gates' gradient), the hidden gates'
// gradient [dR, dZ, dN·r] (into hiddenGrad's row) and the direct path g·z (into direct).
//   dN = g·(1 − z)·(1 − n²)   dR = dN·hn·r·(1 − r)   dZ = g·(h_{k−1} − n)·z·(1 − z)
template <typename T>
PATROL_VECTOR_CLONES void gruBackwardRow(int64_t h, const T *__restrict carried, const T *__restrict outGrad,
                                         const T *__restrict r, const T *__restrict z, const T *__restrict n,
                                         const T *__restrict hiddenN, const T *__restrict previous, T *__restrict dR,
                                         T *__restrict dZ, T *__restrict dN, T *__restrict hiddenR, T *__restrict hiddenZ,
                                         T *__restrict hiddenNGrad, T *__restrict direct)
{
    for (int64_t j = 0; j < h; ++j) {
        const T g = carried[j] + outGrad[j];
        const T gradN = g * (T(1) - z[j]) * (T(1) - n[j] * n[j]);
        const T gradR = gradN * hiddenN[j] * r[j] * (T(1) - r[j]);
        const T gradZ = g * (previous[j] - n[j]) * z[j] * (T(1) - z[j]);
        dR[j] = gradR;
        dZ[j] = gradZ;
        dN[j] = gradN;
        hiddenR[j] = gradR;
        hiddenZ[j] = gradZ;
        hiddenNGrad[j] = gradN * r[j];
        direct[j] = g * z[j];
    }
}

template <typename T>
void gruBackwardStep(int64_t rows, int64_t h, const T *carried, const T *outGrad, int64_t outGradStride, const T *rz,
                     int64_t rzStride, const T *n, const T *hiddenN, int64_t hStride, const T *previous,
                     int64_t previousStride, T *xGrad, T *hiddenGrad, int64_t gradStride, T *direct)
{
    for (int64_t i = 0; i < rows; ++i) {
        const T *r = rz + i * rzStride;
        T *dx = xGrad + i * gradStride, *dh = hiddenGrad + i * gradStride;
        gruBackwardRow<T>(h, carried + i * h, outGrad + i * outGradStride, r, r + h, n + i * hStride,
                          hiddenN + i * hStride, previous + i * previousStride, dx, dx + h, dx + 2 * h, dh, dh + h,
                          dh + 2 * h, direct + i * h);
    }
}

// The recurrence on precomputed input gates: xGates [S, T, 3H] = x·W_ihᵀ + b_ih + [b_hr, b_hz, 0]
// (the r and z gates' hidden biases folded in); bHn is the n gate's hidden bias, inside r·(·).
class GruRecurrence : public torch::autograd::Function<GruRecurrence>
{
public:
    static variable_list forward(AutogradContext *ctx, const Tensor &xGates, const Tensor &h0, const Tensor &wHh,
                                 const Tensor &bHn)
    {
        const auto s = xGates.size(0), t = xGates.size(1), h = wHh.size(1);
        auto outputs = torch::empty({s, t, h}, xGates.options());
        auto rz = torch::empty({s, t, 2 * h}, xGates.options());  // r and z after the sigmoid
        auto n = torch::empty({s, t, h}, xGates.options());       // n after the tanh
        auto hiddenN = torch::empty({s, t, h}, xGates.options()); // W_hn·h + b_hn
        const auto wRzT = wHh.narrow(0, 0, 2 * h).t(), wNT = wHh.narrow(0, 2 * h, h).t();
        Tensor state = h0;
        for (int64_t k = 0; k < t; ++k) {
            const auto x = xGates.select(1, k);
            auto rzK = rz.select(1, k);
            rzK.copy_(x.narrow(1, 0, 2 * h));
            rzK.addmm_(state, wRzT);
            rzK.sigmoid_();
            auto hiddenNK = hiddenN.select(1, k);
            torch::addmm_out(hiddenNK, bHn, state, wNT);
            auto nK = n.select(1, k);
            torch::addcmul_out(nK, x.narrow(1, 2 * h, h), rzK.narrow(1, 0, h), hiddenNK);
            nK.tanh_();
            auto next = outputs.select(1, k);
            torch::lerp_out(next, nK, state, rzK.narrow(1, h, h)); // (1 − z)·n + z·h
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
        Tensor carried = grads[1].defined() ? grads[1].squeeze(0).contiguous().clone() : torch::zeros({s, h}, outputs.options());
        Tensor direct = torch::empty({s, h}, outputs.options());
        const Tensor outGrad = grads[0].defined() ? grads[0].contiguous() : torch::zeros({s, t, h}, outputs.options());
        const auto h0c = h0.contiguous();
        for (int64_t k = t - 1; k >= 0; --k) {
            AT_DISPATCH_FLOATING_TYPES(outputs.scalar_type(), "gruBackwardStep", [&] {
                const scalar_t *previous = k > 0 ? outputs.data_ptr<scalar_t>() + (k - 1) * h : h0c.data_ptr<scalar_t>();
                gruBackwardStep<scalar_t>(s, h, carried.data_ptr<scalar_t>(),
                                          outGrad.data_ptr<scalar_t>() + k * h, t * h,
                                          rz.data_ptr<scalar_t>() + k * 2 * h, t * 2 * h, n.data_ptr<scalar_t>() + k * h,
                                          hiddenN.data_ptr<scalar_t>() + k * h, t * h, previous, k > 0 ? t * h : h,
                                          xGrad.data_ptr<scalar_t>() + k * 3 * h, hiddenGrad.data_ptr<scalar_t>() + k * 3 * h,
                                          t * 3 * h, direct.data_ptr<scalar_t>());
            });
            direct.addmm_(hiddenGrad.select(1, k), wHh); // the direct path z·g plus the gates' W_hh
            std::swap(carried, direct);
        }
        const auto previous = torch::cat({h0.unsqueeze(1), outputs.narrow(1, 0, t - 1)}, 1).reshape({s * t, h});
        const auto flatHidden = hiddenGrad.reshape({s * t, 3 * h});
        return {xGrad, carried, torch::mm(flatHidden.t(), previous),
                flatHidden.narrow(1, 2 * h, h).sum(0)};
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
    const auto h = wHh.size(1);
    const auto inputBias = bIh + torch::cat({bHh.narrow(0, 0, 2 * h), torch::zeros({h}, bHh.options())});
    const auto xGates = torch::addmm(inputBias, x.reshape({s * t, x.size(2)}), wIh.t()).view({s, t, 3 * h});
    auto out = GruRecurrence::apply(xGates, h0.squeeze(0).contiguous(), wHh, bHh.narrow(0, 2 * h, h));
    return {out[0], out[1]};
}

} // namespace patrol
