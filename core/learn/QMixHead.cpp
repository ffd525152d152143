#include "QMixHead.h"

#include <torch/torch.h>

#include <cmath>

namespace patrol {

namespace {

using torch::Tensor;
using torch::autograd::AutogradContext;
using torch::autograd::variable_list;

template <typename T>
T signOf(T x)
{
    return static_cast<T>((x > 0) - (x < 0));
}

// hid [B, E] = ELU(b1 + Σ_n v_n·|W1_n|), kept for the backward; returns Vtot [B].
template <typename T>
void headForward(const T *hyper, const T *values, const T *v2w, T v2b, T *hid, T *out, int64_t rows, int64_t n,
                 int64_t e)
{
    const int64_t f = e * (n + 3);
    for (int64_t r = 0; r < rows; ++r) {
        const T *h = hyper + r * f;
        const T *v = values + r * n;
        T *a = hid + r * e;
        const T *b1 = h + n * e, *wf = b1 + e, *v1 = wf + e;
        for (int64_t j = 0; j < e; ++j)
            a[j] = b1[j];
        for (int64_t k = 0; k < n; ++k) {
            const T vk = v[k];
            const T *w = h + k * e;
            for (int64_t j = 0; j < e; ++j)
                a[j] += vk * std::abs(w[j]);
        }
        T total = 0, value = 0;
        for (int64_t j = 0; j < e; ++j) {
            const T x = a[j];
            a[j] = x > 0 ? x : std::expm1(x);
            total += a[j] * std::abs(wf[j]);
            value += (v1[j] > 0 ? v1[j] : T(0)) * v2w[j];
        }
        out[r] = total + value + v2b;
    }
}

// Gradients of the rows' Vtot with respect to hyper, values and V(s)'s output weights.
template <typename T>
void headBackward(const T *hyper, const T *values, const T *v2w, const T *hid, const T *grad, T *dHyper, T *dValues,
                  T *reluV1, int64_t rows, int64_t n, int64_t e)
{
    const int64_t f = e * (n + 3);
    for (int64_t r = 0; r < rows; ++r) {
        const T g = grad[r];
        const T *h = hyper + r * f;
        const T *v = values + r * n;
        const T *hr = hid + r * e;
        const T *wf = h + (n + 1) * e, *v1 = wf + e;
        T *dh = dHyper + r * f;
        T *dA = dh + n * e; // db1 = dA
        T *dWf = dA + e, *dV1 = dWf + e;
        T *relu = reluV1 + r * e;
        for (int64_t j = 0; j < e; ++j) {
            const T hv = hr[j];
            // ELU'(a) = 1 for a > 0, e^a = ELU(a) + 1 otherwise (ELU(a) > 0 exactly when a > 0).
            dA[j] = g * std::abs(wf[j]) * (hv > 0 ? T(1) : hv + 1);
            dWf[j] = g * hv * signOf(wf[j]);
            const bool active = v1[j] > 0;
            dV1[j] = active ? g * v2w[j] : T(0);
            relu[j] = active ? v1[j] : T(0);
        }
        for (int64_t k = 0; k < n; ++k) {
            const T vk = v[k];
            const T *w = h + k * e;
            T *dw = dh + k * e;
            T dv = 0;
            for (int64_t j = 0; j < e; ++j) {
                dv += dA[j] * std::abs(w[j]);
                dw[j] = dA[j] * vk * signOf(w[j]);
            }
            dValues[r * n + k] = dv;
        }
    }
}

class QMixHeadFunction : public torch::autograd::Function<QMixHeadFunction>
{
public:
    static Tensor forward(AutogradContext *ctx, const Tensor &hyperIn, const Tensor &valuesIn, const Tensor &v2WeightIn,
                          const Tensor &v2BiasIn)
    {
        const auto hyper = hyperIn.contiguous(), values = valuesIn.contiguous();
        const auto v2Weight = v2WeightIn.contiguous(), v2Bias = v2BiasIn.contiguous();
        const int64_t rows = hyper.size(0), n = values.size(1), e = v2Weight.size(1);
        TORCH_CHECK(hyper.dim() == 2 && values.dim() == 2 && values.size(0) == rows && hyper.size(1) == e * (n + 3),
                    "qmixHead: hyper must be [B, E·(N+3)] and values [B, N]");
        auto hid = torch::empty({rows, e}, hyper.options());
        auto out = torch::empty({rows}, hyper.options());
        AT_DISPATCH_FLOATING_TYPES(hyper.scalar_type(), "qmixHead", [&] {
            headForward<scalar_t>(hyper.data_ptr<scalar_t>(), values.data_ptr<scalar_t>(), v2Weight.data_ptr<scalar_t>(),
                                  v2Bias.item<scalar_t>(), hid.data_ptr<scalar_t>(), out.data_ptr<scalar_t>(), rows, n, e);
        });
        ctx->save_for_backward({hyper, values, v2Weight, hid});
        return out;
    }

    static variable_list backward(AutogradContext *ctx, variable_list grads)
    {
        const auto saved = ctx->get_saved_variables();
        const auto &hyper = saved[0], &values = saved[1], &v2Weight = saved[2], &hid = saved[3];
        const auto grad = grads[0].contiguous();
        const int64_t rows = hyper.size(0), n = values.size(1), e = v2Weight.size(1);
        auto dHyper = torch::empty_like(hyper);
        auto dValues = torch::empty_like(values);
        auto reluV1 = torch::empty({rows, e}, hyper.options());
        AT_DISPATCH_FLOATING_TYPES(hyper.scalar_type(), "qmixHeadBackward", [&] {
            headBackward<scalar_t>(hyper.data_ptr<scalar_t>(), values.data_ptr<scalar_t>(), v2Weight.data_ptr<scalar_t>(),
                                   hid.data_ptr<scalar_t>(), grad.data_ptr<scalar_t>(), dHyper.data_ptr<scalar_t>(),
                                   dValues.data_ptr<scalar_t>(), reluV1.data_ptr<scalar_t>(), rows, n, e);
        });
        // V(s)'s output layer: one product over the rows.
        auto dV2Weight = torch::mm(grad.unsqueeze(0), reluV1);
        auto dV2Bias = grad.sum().view({1});
        return {dHyper, dValues, dV2Weight, dV2Bias};
    }
};

} // namespace

at::Tensor qmixHead(const at::Tensor &hyper, const at::Tensor &values, const at::Tensor &v2Weight, const at::Tensor &v2Bias)
{
    return QMixHeadFunction::apply(hyper, values, v2Weight, v2Bias);
}

} // namespace patrol
