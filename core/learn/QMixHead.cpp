#include "QMixHead.h"

#include <torch/torch.h>

#include <cmath>

namespace patrol {

namespace {

using torch::Tensor;
using torch::autograd::AutogradContext;
using torch::autograd::variable_list;

// The kernels are plain loops that GCC vectorises; target_clones adds an AVX2 build of each,
// picked at load time on the CPUs that have it (Debian's baseline is SSE2). Reductions keep eight
// partial sums, so that they vectorise without reassociating a single sum.
#define PATROL_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))

// |x|' = sgn(x): 0 at 0, as libtorch's abs backward.
template <typename T>
inline T sign(T x)
{
    return T(x > 0) - T(x < 0);
}

template <typename T>
inline T dot8(const T *x, const T *y, int64_t e)
{
    T acc[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    int64_t j = 0;
    for (; j + 8 <= e; j += 8)
        for (int u = 0; u < 8; ++u)
            acc[u] += x[j + u] * y[j + u];
    T total = 0;
    for (; j < e; ++j)
        total += x[j] * y[j];
    return total + ((acc[0] + acc[1]) + (acc[2] + acc[3])) + ((acc[4] + acc[5]) + (acc[6] + acc[7]));
}

// pre [B, E] = b1 + Σ_n v_n·|W1_n| (ELU follows in libtorch, whose exp is vectorised).
template <typename T>
PATROL_VECTOR_CLONES void headPreActivation(const T *hyper, const T *values, T *pre, int64_t rows, int64_t n, int64_t e)
{
    const int64_t f = e * (n + 3);
    for (int64_t r = 0; r < rows; ++r) {
        const T *h = hyper + r * f;
        const T *v = values + r * n;
        T *a = pre + r * e;
        const T *b1 = h + n * e;
        for (int64_t j = 0; j < e; ++j)
            a[j] = b1[j];
        for (int64_t k = 0; k < n; ++k) {
            const T vk = v[k];
            const T *w = h + k * e;
            for (int64_t j = 0; j < e; ++j)
                a[j] += vk * std::abs(w[j]);
        }
    }
}

// Vtot [B] = Σ_j hid_j·|Wf_j| + Σ_j ReLU(V1_j)·v2_j + c2, with scratch [2E] per call.
template <typename T>
PATROL_VECTOR_CLONES void headOutput(const T *hyper, const T *hid, const T *v2w, T v2b, T *out, int64_t rows, int64_t n,
                                     int64_t e, T *scratch)
{
    const int64_t f = e * (n + 3);
    T *absWf = scratch, *relu = scratch + e;
    for (int64_t r = 0; r < rows; ++r) {
        const T *wf = hyper + r * f + (n + 1) * e, *v1 = wf + e;
        for (int64_t j = 0; j < e; ++j) {
            absWf[j] = std::abs(wf[j]);
            relu[j] = v1[j] > 0 ? v1[j] : T(0);
        }
        out[r] = dot8(hid + r * e, absWf, e) + dot8(relu, v2w, e) + v2b;
    }
}

// One row's gradients (restrict: the compiler may vectorise without alias checks).
template <typename T>
inline void rowBackward(const T g, const T *__restrict w1, const T *__restrict wf, const T *__restrict v1,
                        const T *__restrict v, const T *__restrict hid, const T *__restrict v2w, T *__restrict dW1,
                        T *__restrict dB1, T *__restrict dWf, T *__restrict dV1, T *__restrict relu, T *__restrict dValues,
                        T *__restrict absW, int64_t n, int64_t e)
{
    for (int64_t j = 0; j < e; ++j) {
        const T hv = hid[j];
        // ELU'(a) = 1 for a > 0, e^a = ELU(a) + 1 otherwise (ELU(a) > 0 exactly when a > 0).
        dB1[j] = g * std::abs(wf[j]) * (hv > 0 ? T(1) : hv + 1);
        dWf[j] = g * hv * sign(wf[j]);
        const T on = T(v1[j] > 0);
        dV1[j] = on * g * v2w[j];
        relu[j] = on * v1[j];
    }
    for (int64_t k = 0; k < n; ++k) {
        const T *__restrict w = w1 + k * e;
        T *__restrict dw = dW1 + k * e;
        const T vk = v[k];
        for (int64_t j = 0; j < e; ++j) {
            absW[j] = std::abs(w[j]);
            dw[j] = dB1[j] * vk * sign(w[j]);
        }
        dValues[k] = dot8(dB1, absW, e);
    }
}

// Gradients of the rows' Vtot with respect to hyper and values; reluV1 [B, E] for V(s)'s weights.
template <typename T>
PATROL_VECTOR_CLONES void headBackward(const T *hyper, const T *values, const T *v2w, const T *hid, const T *grad,
                                       T *dHyper, T *dValues, T *reluV1, int64_t rows, int64_t n, int64_t e, T *scratch)
{
    const int64_t f = e * (n + 3);
    for (int64_t r = 0; r < rows; ++r) {
        const T *h = hyper + r * f;
        T *dh = dHyper + r * f;
        rowBackward(grad[r], h, h + (n + 1) * e, h + (n + 2) * e, values + r * n, hid + r * e, v2w, dh, dh + n * e,
                    dh + (n + 1) * e, dh + (n + 2) * e, reluV1 + r * e, dValues + r * n, scratch, n, e);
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
        auto scratch = torch::empty({2 * e}, hyper.options());
        AT_DISPATCH_FLOATING_TYPES(hyper.scalar_type(), "qmixHead", [&] {
            headPreActivation<scalar_t>(hyper.data_ptr<scalar_t>(), values.data_ptr<scalar_t>(), hid.data_ptr<scalar_t>(), rows, n, e);
            torch::elu_(hid);
            headOutput<scalar_t>(hyper.data_ptr<scalar_t>(), hid.data_ptr<scalar_t>(), v2Weight.data_ptr<scalar_t>(),
                                 v2Bias.item<scalar_t>(), out.data_ptr<scalar_t>(), rows, n, e, scratch.data_ptr<scalar_t>());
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
        auto scratch = torch::empty({e}, hyper.options());
        AT_DISPATCH_FLOATING_TYPES(hyper.scalar_type(), "qmixHeadBackward", [&] {
            headBackward<scalar_t>(hyper.data_ptr<scalar_t>(), values.data_ptr<scalar_t>(), v2Weight.data_ptr<scalar_t>(),
                                   hid.data_ptr<scalar_t>(), grad.data_ptr<scalar_t>(), dHyper.data_ptr<scalar_t>(),
                                   dValues.data_ptr<scalar_t>(), reluV1.data_ptr<scalar_t>(), rows, n, e,
                                   scratch.data_ptr<scalar_t>());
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
