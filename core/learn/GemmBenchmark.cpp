#include "GemmBenchmark.h"

#include "Trainer.h"

#include <QElapsedTimer>

#include <torch/torch.h>
#include <torch/version.h>

#include <algorithm>

namespace patrol {

namespace {

struct GemmShape
{
    const char *name;
    int64_t inputs;
    int64_t outputs;
};

// Seconds per call of f, the best of `repeats` after one warm-up call.
template<typename F>
double bestSeconds(int repeats, F &&f)
{
    f();
    double best = 1e30;
    for (int k = 0; k < repeats; ++k) {
        QElapsedTimer t;
        t.start();
        f();
        best = std::min(best, t.nsecsElapsed() / 1e9);
    }
    return best;
}

} // namespace

QString GemmBenchmark::libtorchVersion()
{
    return QStringLiteral(TORCH_VERSION);
}

std::vector<GemmMeasurement> GemmBenchmark::run(int threads, int64_t rows, int repeats)
{
    tuneForTraining(threads);
    torch::NoGradGuard noGrad;
    torch::manual_seed(1);
    // N = 5, D = 103 (L = 3): the QMIX hypernetworks fused (E·N + 3E = 2,048 outputs of the
    // 515-wide state), the GRU's 3H gates, a 256-wide layer.
    const GemmShape shapes[] = {
        {"qmix hypernetworks 515 -> 2048", 515, 2048},
        {"qmix hypernetwork block 103 -> 2048", 103, 2048},
        {"gru gates 256 -> 768", 256, 768},
        {"layer 256 -> 256", 256, 256},
    };
    std::vector<GemmMeasurement> results;
    for (const auto &s : shapes) {
        const auto x = torch::randn({rows, s.inputs});
        const auto w = torch::randn({s.outputs, s.inputs});
        const auto wt = w.t().contiguous();
        const auto g = torch::randn({rows, s.outputs});
        const double flops = 2.0 * rows * s.inputs * s.outputs;
        const double forward = bestSeconds(repeats, [&] { (void)torch::mm(x, w.t()); });
        const double forwardStored = bestSeconds(repeats, [&] { (void)torch::mm(x, wt); });
        const double weightGrad = bestSeconds(repeats, [&] { (void)torch::mm(g.t(), x); });
        results.push_back({QString::fromLatin1(s.name), rows, s.inputs, s.outputs, flops / forward / 1e9, flops / forwardStored / 1e9,
                           flops / weightGrad / 1e9});
    }
    return results;
}

double GemmMeasurement::best() const
{
    return std::max({forwardGflops, forwardStoredTransposedGflops, weightGradientGflops});
}

double GemmBenchmark::ceilingGflops(const std::vector<GemmMeasurement> &measurements)
{
    double best = 0.0;
    for (const auto &m : measurements)
        best = std::max(best, m.best());
    return best;
}

} // namespace patrol
