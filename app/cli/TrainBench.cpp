#include "TrainBench.h"

#include "learn/GemmBenchmark.h"

#include "DataPaths.h"

#include "EvaluateCommand.h"
#include "PatrolError.h"
#include "TrainCommand.h"
#include "learn/UpdateCost.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTextStream>


#include <algorithm>
#include <vector>

namespace patrol::cli {

int runTrainBench(const QStringList &arguments)
{
    QTextStream out(stdout);
    QTextStream err(stderr);
    if (arguments.contains(QStringLiteral("--help"))) {
        out << "Usage: patrol bench train [--cells cells.jsonl] [--preset lean|paper] [--algo vdppo] [--threads T]\n"
               "                          [--iterations K] [--json bench.json] [any `patrol train` option]\n"
               "Defaults: the Mesa reference cells, N=5, L=3, best start, 3 timed iterations after 1 warm-up.\n";
        return 0;
    }
    try {
        QStringList args = arguments;
        if (!args.contains(QStringLiteral("--cells")))
            args << QStringLiteral("--cells") << DataPaths::benchmarkCellsPath();
        int iterations = 3;
        QString jsonPath;
        for (int k = 0; k + 1 < args.size(); ++k) {
            if (args[k] == QLatin1String("--iterations"))
                iterations = std::max(1, args[k + 1].toInt());
            else if (args[k] == QLatin1String("--json"))
                jsonPath = args[k + 1];
        }
        auto settings = TrainCommand::parseSettings(args, false);
        QTemporaryDir dir;
        if (!dir.isValid())
            throw PatrolError(QStringLiteral("bench train: cannot create a temporary run folder"));
        settings.runDir = dir.path() + QStringLiteral("/run");
        settings.resume = false;
        const long long perIteration = static_cast<long long>(settings.learn.episodesPerIteration) * settings.scenario.steps;
        settings.learn.totalEnvSteps = perIteration * (iterations + 1);
        settings.learn.evaluationEvery = 1000000;
        settings.learn.checkpointEvery = 1000000;
        settings.learn.evaluationEpisodes = 1;
        tuneForTraining(settings.intraOpThreads());
        Trainer trainer(settings);
        std::vector<double> rates;
        trainer.setRecordCallback([&](const QJsonObject &r) {
            if (r.value(QStringLiteral("type")).toString() == QLatin1String("timing")) {
                rates.push_back(r.value(QStringLiteral("env_steps_per_s")).toDouble());
                out << "  iteration " << r.value(QStringLiteral("iteration")).toInt() << ": "
                    << QString::number(rates.back(), 'f', 0) << " env-steps/s (rollout "
                    << QString::number(r.value(QStringLiteral("rollout_s")).toDouble(), 'f', 2) << " s, prepare "
                    << QString::number(r.value(QStringLiteral("prepare_s")).toDouble(), 'f', 2) << " s, update "
                    << QString::number(r.value(QStringLiteral("update_s")).toDouble(), 'f', 2) << " s)"
                    << (rates.size() == 1 ? " (warm-up)" : "") << "\n"
                    << Qt::flush;
            }
        });
        trainer.run(nullptr);
        double timedSteps = 0, timedSeconds = 0;
        for (size_t k = 1; k < rates.size(); ++k) {
            timedSteps += perIteration;
            timedSeconds += perIteration / rates[k];
        }
        const double rate = timedSeconds > 0 ? timedSteps / timedSeconds : 0.0;
        const UpdateCost cost = UpdateCost::count(settings.learn, settings.scenario.agents, trainer.observationSize(), settings.scenario.steps);
        // The ceiling measured now, on the same threads (the machine is shared: a rate alone says
        // little without what the products themselves reach at the same moment). The actor-critic
        // split runs two sides at once, each on intraOpThreads(): its ceiling is twice one side's.
        const int sides = settings.splitsActorCritic() ? 2 : 1;
        const double ceiling = sides * GemmBenchmark::ceilingGflops(GemmBenchmark::run(settings.intraOpThreads(), 25000, 3));
        const double achieved = cost.flopsPerEnvStep() * rate / 1e9;
        out << "bench train: " << toString(settings.learn.algorithm) << " " << settings.learn.preset << ", N=" << settings.scenario.agents
            << " L=" << settings.scenario.lineOfSight << ", " << settings.learn.episodesPerIteration << " episodes/iteration, threads "
            << settings.threads << " (" << toString(settings.threadSplit) << ")" << ": " << QString::number(rate, 'f', 0) << " env-steps/s\n"
            << "  matrix products: " << QString::number(cost.flopsPerEnvStep() / 1e6, 'f', 1) << " MFLOP per env step (UpdateCost), "
            << QString::number(achieved, 'f', 1) << " GFLOP/s at this rate\n"
            << "  bench gemm ceiling now: " << QString::number(ceiling, 'f', 1) << " GFLOP/s"
            << (sides > 1 ? " (two sides at once, each at one side's ceiling)" : "") << "; the training reaches "
            << QString::number(100.0 * achieved / std::max(1e-9, ceiling), 'f', 1) << " % of it\n";
        if (!jsonPath.isEmpty()) {
            QJsonObject o;
            o[QStringLiteral("env_steps_per_s")] = rate;
            o[QStringLiteral("algorithm")] = toString(settings.learn.algorithm);
            o[QStringLiteral("preset")] = settings.learn.preset;
            o[QStringLiteral("threads")] = settings.threads;
            o[QStringLiteral("thread_split")] = toString(settings.threadSplit);
            o[QStringLiteral("intra_op_threads")] = settings.intraOpThreads();
            o[QStringLiteral("timed_iterations")] = static_cast<int>(rates.size()) - 1;
            o[QStringLiteral("env_steps_per_iteration")] = static_cast<double>(perIteration);
            o[QStringLiteral("scenario")] = settings.scenario.toJson();
            o[QStringLiteral("learn")] = settings.learn.toJson();
            o[QStringLiteral("cells")] = settings.cellsPath;
            o[QStringLiteral("libtorch")] = GemmBenchmark::libtorchVersion();
            o[QStringLiteral("cost")] = cost.toJson();
            o[QStringLiteral("gflop_per_s")] = achieved;
            o[QStringLiteral("gemm_ceiling_gflop_per_s")] = ceiling;
            o[QStringLiteral("gemm_ceiling_sides")] = sides;
            o[QStringLiteral("fraction_of_gemm_ceiling")] = achieved / std::max(1e-9, ceiling);
            writeJsonFile(QStringLiteral("--json"), jsonPath, o);
        }
        return 0;
    } catch (const PatrolError &e) {
        err << "patrol bench train: " << e.message() << "\n";
        return 1;
    }
}

} // namespace patrol::cli
