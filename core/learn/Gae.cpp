#include "Gae.h"

#include <torch/torch.h>

namespace patrol {

GaeResult computeGae(const at::Tensor &rewards, const at::Tensor &values, double gamma, double lambda)
{
    auto r = rewards.to(torch::kFloat64).contiguous();
    auto v = values.to(torch::kFloat64).contiguous();
    const auto s = r.size(0);
    const auto t = r.size(1);
    auto adv = torch::empty_like(r);
    auto ra = r.accessor<double, 2>();
    auto va = v.accessor<double, 2>();
    auto aa = adv.accessor<double, 2>();
    for (int64_t i = 0; i < s; ++i) {
        double running = 0.0;
        for (int64_t k = t - 1; k >= 0; --k) {
            const double next = k + 1 < t ? va[i][k + 1] : 0.0;
            const double delta = ra[i][k] + gamma * next - va[i][k];
            running = delta + gamma * lambda * running;
            aa[i][k] = running;
        }
    }
    return {adv, adv + v};
}

at::Tensor standardiseAdvantages(const at::Tensor &advantages)
{
    const auto mean = advantages.mean();
    const auto std = advantages.std(/*unbiased=*/false);
    return (advantages - mean) / torch::clamp_min(std, 1e-4);
}

} // namespace patrol
