#include "PlanBench.h"

#include "CellTable.h"
#include "DataPaths.h"
#include "EvaluateCommand.h"
#include "PatrolError.h"
#include "PlanCommand.h"
#include "env/CoverageMetrics.h"
#include "env/PatrolGraph.h"
#include "plan/PatrolPlanner.h"
#include "plan/RandomisedPlanner.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonObject>
#include <QTextStream>

#include <chrono>

namespace patrol::cli {

namespace {

QString loadAverage()
{
    QFile f(QStringLiteral("/proc/loadavg"));
    if (!f.open(QIODevice::ReadOnly))
        return QStringLiteral("unknown");
    return QString::fromLatin1(f.readAll()).section(QLatin1Char(' '), 0, 2);
}

} // namespace

namespace {

// The pool and the distribution of `patrol plan --randomised`, timed.
int runRandomisedPlanBench(const QStringList &args)
{
    QTextStream out(stdout);
    QTextStream err(stderr);
    if (args.contains(QLatin1String("--help")) || args.contains(QLatin1String("-h"))) {
        out << "Usage: patrol bench plan --randomised [--cells cells.jsonl] [--agents 5] [--episodes 100] [--pool 500]\n"
               "                         [--target 0.95] [--psi 3,5,10,20] [--objective predictability|entropy-rate] [--json bench.json]\n"
               "Builds the pool and the distribution from the best start (one thread; --init random: a pool per episode)\n"
               "and prints the seconds of the deterministic plans, the pool and the distribution, the pool size, the predictability and the load.\n";
        return 0;
    }
    try {
        RandomisedPlanRequest request;
        request.scenario.start = StartMode::Best;
        QString cellsPath = DataPaths::benchmarkCellsPath(), jsonPath;
        for (int k = 0; k < args.size(); ++k) {
            const QString a = args[k];
            if (EvaluateCommand::parseScenarioFlag(args, k, request.scenario))
                continue;
            if (a == QLatin1String("--cells"))
                cellsPath = EvaluateCommand::takeValue(args, k);
            else if (a == QLatin1String("--episodes"))
                request.episodes = EvaluateCommand::toInt(a, EvaluateCommand::takeValue(args, k), 1);
            else if (a == QLatin1String("--pool"))
                request.config.pool = EvaluateCommand::toInt(a, EvaluateCommand::takeValue(args, k), 1);
            else if (a == QLatin1String("--target"))
                request.config.target = EvaluateCommand::toNumber(a, EvaluateCommand::takeValue(args, k));
            else if (a == QLatin1String("--psi"))
                request.config.psi = PlanCommand::parsePsiList(EvaluateCommand::takeValue(args, k));
            else if (a == QLatin1String("--objective"))
                request.config.objective = mixtureObjectiveFromName(EvaluateCommand::takeValue(args, k));
            else if (a == QLatin1String("--json"))
                jsonPath = EvaluateCommand::takeValue(args, k);
            else
                throw PatrolError(QStringLiteral("%1: unknown option (see patrol bench plan --randomised --help)").arg(a));
        }
        request.config.validate();
        const CellTable cells = CellTable::readJsonl(cellsPath);
        const PatrolGraph graph(cells, request.scenario.skipEdgesTowardNodeZero);
        request.scenario.validate(graph.zoneNodeCount());
        const auto begin = std::chrono::steady_clock::now();
        const RandomisedPlanReport report = RandomisedPlanner::plan(graph, request);
        const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        const QString load = loadAverage();
        out << "cells " << cellsPath << ": M = " << graph.nodeCount() << ", |C| = " << graph.zoneNodeCount() << ", N = " << request.scenario.agents
            << ", " << request.episodes << " episodes, target " << request.config.target << "\n";
        out << "deterministic plans " << QString::number(report.deterministicSeconds, 'f', 2) << " s, pool " << QString::number(report.poolSeconds, 'f', 2)
            << " s (" << report.poolSize() << " plans in " << report.sets.size() << " start sets, " << report.restarts() << " restarts), distribution "
            << QString::number(report.mixtureSeconds, 'f', 2) << " s (constraint " << (report.constraintMet() ? "met" : "NOT met") << ")\n";
        out << "pool + distribution " << QString::number(report.poolSeconds + report.mixtureSeconds, 'f', 2) << " s, total "
            << QString::number(total, 'f', 2) << " s, positional predictability " << QString::number(report.predictability, 'f', 3)
            << ", load average " << load << "\n";
        if (!jsonPath.isEmpty()) {
            QJsonObject o;
            o.insert(QStringLiteral("cells"), cellsPath);
            o.insert(QStringLiteral("scenario"), request.scenario.toJson());
            o.insert(QStringLiteral("config"), request.config.toJson());
            o.insert(QStringLiteral("deterministic_seconds"), report.deterministicSeconds);
            o.insert(QStringLiteral("pool_seconds"), report.poolSeconds);
            o.insert(QStringLiteral("mixture_seconds"), report.mixtureSeconds);
            o.insert(QStringLiteral("total_seconds"), total);
            o.insert(QStringLiteral("pool_size"), report.poolSize());
            o.insert(QStringLiteral("positional_predictability"), report.predictability);
            o.insert(QStringLiteral("load_average"), load);
            writeJsonFile(QStringLiteral("--json"), jsonPath, o);
        }
        return 0;
    } catch (const PatrolError &e) {
        err << "patrol bench plan: " << e.message() << "\n";
        return 1;
    }
}

} // namespace

int runPlanBench(const QStringList &args)
{
    QTextStream out(stdout);
    QTextStream err(stderr);
    if (args.contains(QLatin1String("--randomised"))) {
        QStringList rest = args;
        rest.removeAll(QStringLiteral("--randomised"));
        return runRandomisedPlanBench(rest);
    }
    if (args.contains(QLatin1String("--help")) || args.contains(QLatin1String("-h"))) {
        out << "Usage: patrol bench plan [--cells cells.jsonl] [--agents 5] [--init best|random] [--episodes S]\n"
               "                         [--psi 3,5,10,20] [--objective top|sigma] [--convention post-step|with-starts]\n"
               "                         [--seconds 10] [--iterations 3000] [--bound-iterations 400] [--ng 8] [--json bench.json]\n"
               "Plans every psi listed (one thread) and prints per psi the seconds, the value (Top cells covered, or\n"
               "sigma), the bound, its kind and the gap (means over episodes), then the total time and the load\n"
               "average it ran under.\n";
        return 0;
    }
    try {
        ScenarioConfig scenario;
        scenario.start = StartMode::Best;
        PlanConfig plan;
        QString cellsPath = DataPaths::benchmarkCellsPath(), jsonPath;
        std::vector<int> psiList(CoverageMetrics::kPsi.begin(), CoverageMetrics::kPsi.end());
        std::optional<int> episodes;
        for (int k = 0; k < args.size(); ++k) {
            const QString a = args[k];
            if (EvaluateCommand::parseScenarioFlag(args, k, scenario))
                continue;
            if (a == QLatin1String("--cells"))
                cellsPath = EvaluateCommand::takeValue(args, k);
            else if (a == QLatin1String("--episodes"))
                episodes = EvaluateCommand::toInt(a, EvaluateCommand::takeValue(args, k), 1);
            else if (a == QLatin1String("--psi"))
                psiList = PlanCommand::parsePsiList(EvaluateCommand::takeValue(args, k));
            else if (a == QLatin1String("--objective"))
                plan.objective = planObjectiveFromName(EvaluateCommand::takeValue(args, k));
            else if (a == QLatin1String("--convention"))
                plan.convention = planConventionFromName(EvaluateCommand::takeValue(args, k));
            else if (a == QLatin1String("--seconds"))
                plan.seconds = EvaluateCommand::toNumber(a, EvaluateCommand::takeValue(args, k));
            else if (a == QLatin1String("--iterations"))
                plan.searchIterations = EvaluateCommand::toInt(a, EvaluateCommand::takeValue(args, k), 0);
            else if (a == QLatin1String("--bound-iterations"))
                plan.boundIterations = EvaluateCommand::toInt(a, EvaluateCommand::takeValue(args, k), 0);
            else if (a == QLatin1String("--ng"))
                plan.ngSize = EvaluateCommand::toInt(a, EvaluateCommand::takeValue(args, k), 0);
            else if (a == QLatin1String("--json"))
                jsonPath = EvaluateCommand::takeValue(args, k);
            else
                throw PatrolError(QStringLiteral("%1: unknown option (see patrol bench plan --help)").arg(a));
        }
        plan.validate();
        const CellTable cells = CellTable::readJsonl(cellsPath);
        const PatrolGraph graph(cells, scenario.skipEdgesTowardNodeZero);
        scenario.validate(graph.zoneNodeCount());
        PlanRequest request;
        request.scenario = scenario;
        request.episodes = episodes ? *episodes : (scenario.start == StartMode::Best ? 1 : 100);
        out << "cells " << cellsPath << ": M = " << graph.nodeCount() << ", |C| = " << graph.zoneNodeCount() << ", N = " << scenario.agents
            << ", init " << startModeName(scenario.start) << ", " << request.episodeCount() << " episode(s), " << planObjectiveName(plan.objective)
            << ", " << planConventionName(plan.convention) << ", cap " << plan.seconds << " s per plan\n";
        out << "psi  seconds  value    bound  kind  gap %  optimal\n";
        out.flush();
        QJsonArray rows;
        const auto begin = std::chrono::steady_clock::now();
        for (int psi : psiList) {
            request.plan = plan;
            request.plan.psi = psi;
            const auto t0 = std::chrono::steady_clock::now();
            const PlanReport report = PatrolPlanner::plan(graph, request);
            const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            out << QString::number(psi).leftJustified(5) << QString::number(s, 'f', 2).leftJustified(9)
                << QString::number(report.meanValue(), 'f', report.plans.size() == 1 ? 0 : 2).leftJustified(9)
                << QString::number(report.meanBound(), 'f', report.plans.size() == 1 ? 0 : 2).leftJustified(7)
                << planBoundKindName(report.boundKind()).leftJustified(6) << QString::number(100.0 * report.gap(), 'f', 2).leftJustified(7)
                << (report.allOptimal() ? "yes" : "no") << "\n";
            out.flush();
            QJsonObject row = report.toJson();
            row.insert(QStringLiteral("wall_seconds"), s);
            rows.append(row);
        }
        const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        const QString load = loadAverage();
        out << "total " << QString::number(total, 'f', 2) << " s, load average " << load << "\n";
        if (!jsonPath.isEmpty()) {
            QJsonObject o;
            o.insert(QStringLiteral("cells"), cellsPath);
            o.insert(QStringLiteral("nodes"), graph.nodeCount());
            o.insert(QStringLiteral("zone_nodes"), graph.zoneNodeCount());
            o.insert(QStringLiteral("scenario"), scenario.toJson());
            o.insert(QStringLiteral("plan"), plan.toJson());
            o.insert(QStringLiteral("episodes"), request.episodeCount());
            o.insert(QStringLiteral("total_seconds"), total);
            o.insert(QStringLiteral("load_average"), load);
            o.insert(QStringLiteral("plans"), rows);
            writeJsonFile(QStringLiteral("--json"), jsonPath, o);
        }
        return 0;
    } catch (const PatrolError &e) {
        err << "patrol bench plan: " << e.message() << "\n";
        return 1;
    }
}

} // namespace patrol::cli
