#include "GemmBench.h"

#include "EvaluateCommand.h"
#include "PatrolError.h"
#include "learn/Trainer.h"

#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>

#include <torch/torch.h>
#include <torch/version.h>

#include <algorithm>

namespace patrol::cli {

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

int runGemmBench(const QStringList &arguments)
{
    QTextStream out(stdout);
    QTextStream err(stderr);
    if (arguments.contains(QStringLiteral("--help"))) {
        out << "Usage: patrol bench gemm [--threads T] [--rows R] [--repeats K] [--json gemm.json]\n"
               "Float32 matrix products of the paper preset's update (R rows: 25,000 = one minibatch of\n"
               "500 sequences of 50 steps), forward (x·Wᵀ) and weight gradient (gᵀ·x), in GFLOP/s.\n"
               "Defaults: T 1, R 25000, best of K = 5.\n";
        return 0;
    }
    try {
        int threads = 1, repeats = 5;
        int64_t rows = 25000;
        QString jsonPath;
        for (int k = 0; k < arguments.size(); ++k) {
            const QString a = arguments[k];
            auto value = [&]() {
                if (k + 1 >= arguments.size())
                    throw PatrolError(QStringLiteral("%1: expected a value").arg(a));
                return arguments[++k];
            };
            auto positive = [&](const QString &text) {
                bool ok = false;
                const int v = text.toInt(&ok);
                if (!ok || v < 1)
                    throw PatrolError(QStringLiteral("%1: expected a positive integer, got \"%2\"").arg(a, text));
                return v;
            };
            if (a == QLatin1String("--threads"))
                threads = positive(value());
            else if (a == QLatin1String("--rows"))
                rows = positive(value());
            else if (a == QLatin1String("--repeats"))
                repeats = positive(value());
            else if (a == QLatin1String("--json"))
                jsonPath = value();
            else
                throw PatrolError(QStringLiteral("unknown option \"%1\" (see patrol bench gemm --help)").arg(a));
        }
        tuneForTraining(threads);
        torch::NoGradGuard noGrad;
        torch::manual_seed(1);
        // N = 5, D = 103 (L = 3): the QMIX hypernetworks fused (E·N + 3E = 2,048 outputs of the
        // 515-wide state), the GRU's 3H gates, a 256-wide layer.
        const GemmShape shapes[] = {
            {"qmix hypernetworks 515 -> 2048", 515, 2048},
            {"gru gates 256 -> 768", 256, 768},
            {"layer 256 -> 256", 256, 256},
        };
        QJsonArray results;
        out << "bench gemm: libtorch " << TORCH_VERSION << ", " << threads << " thread(s), " << rows << " rows\n";
        for (const auto &s : shapes) {
            const auto x = torch::randn({rows, s.inputs});
            const auto w = torch::randn({s.outputs, s.inputs});
            const auto g = torch::randn({rows, s.outputs});
            const double flops = 2.0 * rows * s.inputs * s.outputs;
            const double forward = bestSeconds(repeats, [&] { (void)torch::mm(x, w.t()); });
            const double weightGrad = bestSeconds(repeats, [&] { (void)torch::mm(g.t(), x); });
            const double fwdRate = flops / forward / 1e9, gradRate = flops / weightGrad / 1e9;
            out << "  " << QString::fromLatin1(s.name).leftJustified(34) << " forward " << QString::number(fwdRate, 'f', 1)
                << " GFLOP/s, weight gradient " << QString::number(gradRate, 'f', 1) << " GFLOP/s\n";
            QJsonObject o;
            o[QStringLiteral("shape")] = QString::fromLatin1(s.name);
            o[QStringLiteral("rows")] = static_cast<double>(rows);
            o[QStringLiteral("inputs")] = static_cast<double>(s.inputs);
            o[QStringLiteral("outputs")] = static_cast<double>(s.outputs);
            o[QStringLiteral("forward_gflop_per_s")] = fwdRate;
            o[QStringLiteral("weight_gradient_gflop_per_s")] = gradRate;
            results.append(o);
        }
        if (!jsonPath.isEmpty()) {
            QJsonObject o;
            o[QStringLiteral("threads")] = threads;
            o[QStringLiteral("libtorch")] = QStringLiteral(TORCH_VERSION);
            o[QStringLiteral("products")] = results;
            writeJsonFile(QStringLiteral("--json"), jsonPath, o);
        }
        return 0;
    } catch (const PatrolError &e) {
        err << "patrol bench gemm: " << e.message() << "\n";
        return 1;
    }
}

} // namespace patrol::cli
