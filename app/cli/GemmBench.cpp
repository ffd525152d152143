#include "GemmBench.h"

#include "EvaluateCommand.h"
#include "PatrolError.h"
#include "learn/GemmBenchmark.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>


namespace patrol::cli {

int runGemmBench(const QStringList &arguments)
{
    QTextStream out(stdout);
    QTextStream err(stderr);
    if (arguments.contains(QStringLiteral("--help"))) {
        out << "Usage: patrol bench gemm [--threads T] [--rows R] [--repeats K] [--json gemm.json]\n"
               "Float32 matrix products of the paper preset's update (R rows: 25,000 = one minibatch of\n"
               "500 sequences of 50 steps), forward (x·Wᵀ, and x·W with W stored transposed) and weight\n"
               "gradient (gᵀ·x), in GFLOP/s.\n"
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
        out << "bench gemm: libtorch " << GemmBenchmark::libtorchVersion() << ", " << threads << " thread(s), " << rows << " rows\n";
        out.flush();
        QJsonArray results;
        for (const GemmMeasurement &m : GemmBenchmark::run(threads, rows, repeats)) {
            out << "  " << m.shape.leftJustified(38) << " forward x·Wᵀ " << QString::number(m.forwardGflops, 'f', 1)
                << ", x·W " << QString::number(m.forwardStoredTransposedGflops, 'f', 1) << " GFLOP/s, weight gradient "
                << QString::number(m.weightGradientGflops, 'f', 1) << " GFLOP/s\n";
            QJsonObject o;
            o[QStringLiteral("shape")] = m.shape;
            o[QStringLiteral("rows")] = static_cast<double>(m.rows);
            o[QStringLiteral("inputs")] = static_cast<double>(m.inputs);
            o[QStringLiteral("outputs")] = static_cast<double>(m.outputs);
            o[QStringLiteral("forward_gflop_per_s")] = m.forwardGflops;
            o[QStringLiteral("forward_stored_transposed_gflop_per_s")] = m.forwardStoredTransposedGflops;
            o[QStringLiteral("weight_gradient_gflop_per_s")] = m.weightGradientGflops;
            results.append(o);
        }
        if (!jsonPath.isEmpty()) {
            QJsonObject o;
            o[QStringLiteral("threads")] = threads;
            o[QStringLiteral("libtorch")] = GemmBenchmark::libtorchVersion();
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
