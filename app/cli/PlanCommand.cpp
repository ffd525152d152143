#include "PlanCommand.h"

#include "CellTable.h"
#include "EvaluateCommand.h"
#include "Feedback.h"
#include "PatrolError.h"
#include "env/CoverageMetrics.h"
#include "env/PatrolGraph.h"
#include "eval/ComparisonTable.h"

#include <QJsonArray>
#include <QTextStream>

#include <algorithm>
#include <cstdio>
#include <unistd.h>

namespace patrol::cli {

QString PlanCommand::usage()
{
    return QStringLiteral(
        "Usage: patrol plan --cells cells.jsonl --agents N --init best|random [options]\n"
        "  --starts starts.json  start nodes per episode: a JSON list of lists (instead of --init's)\n"
        "  --episodes S          episodes (random: 100, best: 1); episode k starts as in `patrol evaluate --seed K`\n"
        "  --seed K              episode k's starts come from mt19937_64(K + k); also seeds the search (1)\n"
        "  --psi 3[,5,10,20]     the Top_psi percentages to plan for, one plan each (3,5,10,20)\n"
        "  --objective top|sigma maximise the Top_psi nodes covered, or their estimated crimes (top)\n"
        "  --convention post-step|with-starts   count the post-step nodes only (trained policies) or the\n"
        "                        start nodes too (the greedy) (post-step)\n"
        "  --seconds 10          time cap of each plan (one psi, one episode): search and bound together\n"
        "  --iterations 3000     search rounds; --bound-iterations 400 subgradient steps; --ng 8 ng-route memory\n"
        "  --no-skip-node-zero   keep edges towards node 0 (model-spec §1.6 quirk off)\n"
        "  --json plan.json      per psi: top, covered, W, bound, bound_W, bound_kind, gap, optimal, seconds\n"
        "  --runs runs.json      the walks in the format of `patrol evaluate --runs` (one psi only)\n"
        "  --table md|csv|latex  layout of the printed rows (md)\n"
        "  --randomised          a mixed strategy instead: see patrol plan --randomised --help\n");
}

QString PlanCommand::randomisedUsage()
{
    return QStringLiteral(
        "Usage: patrol plan --randomised --cells cells.jsonl --agents N --init best|random|hybrid --episodes 100 --seed S --target 0.95\n"
        "                   [--psi 3,5,10,20] [--pool 500] [--objective predictability|entropy-rate] --runs runs.json --json plan.json\n"
        "Each episode draws one plan from a distribution over a pool of distinct near-optimal plans; the\n"
        "distribution minimises the positional predictability (or maximises the entropy rate) subject to an\n"
        "expected W_psi >= target x the deterministic planner's bound for every psi listed.\n"
        "  --init best           every episode from the best start, drawing from one pool; random or hybrid: each\n"
        "                        episode from its own starts (those of patrol evaluate --seed S), with a pool and a\n"
        "                        distribution of its own (the --pool plans and the time cap shared out)\n"
        "  --starts starts.json  one set of start nodes (a JSON list holding one list of N nodes) instead of --init\n"
        "  --episodes S          episodes drawn (100); episode k of seed S is always the same draw\n"
        "  --seed S              seeds the pool's searches and the draws (1)\n"
        "  --target F            fraction 0..1 of the bound every psi's expected W must reach (0.95)\n"
        "  --psi 3,5,10,20       the psi of the constraint; the pool is planned for the largest\n"
        "  --pool 500            distinct plans wanted; --pool-seconds 50 caps the pool's time\n"
        "  --candidates 2        restarts per pool slot, the one sharing fewest agent-steps with the pool kept\n"
        "  --diversity 1         weight of that sharing penalty\n"
        "  --no-wander           keep each plan's walks as the search builds them (shortest paths, then parked at the\n"
        "                        last prize) instead of spending the spare steps at random\n"
        "  --convention post-step|with-starts   as for patrol plan (post-step)\n"
        "  --runs runs.json      the drawn episodes in the format of `patrol evaluate --runs`\n"
        "  --json plan.json      pool, weights, draws, W, positional predictability, entropy rate, timings\n"
        "  --table md|csv|latex  layout of the printed rows (md)\n"
        "  --trade-off 0.8,0.9,0.95,1   also the coverage-predictability trade-off: the deterministic plan and the\n"
        "                        mixed strategy at each target, on the same pool (a table, and \"trade_off\" in --json)\n");
}

QString PlanCommand::formatTradeOff(const std::vector<TradeOffPoint> &points)
{
    QString text = QStringLiteral("\n| Policy | Target | W3 | W5 | W10 | W20 | Positional predictability |\n|---|---:|---:|---:|---:|---:|---:|\n");
    for (const TradeOffPoint &p : points) {
        text += QStringLiteral("| %1 | %2 |").arg(p.policy, p.target ? QString::number(*p.target, 'f', 2) : QStringLiteral("n/a"));
        for (const auto &w : p.w)
            text += QStringLiteral(" %1 |").arg(w ? QString::number(*w, 'f', 3) : QStringLiteral("n/a"));
        text += QStringLiteral(" %1 |\n").arg(p.predictability, 0, 'f', 3);
    }
    return text;
}

QString PlanCommand::formatRandomisedTable(const RandomisedPlanReport &report, const QString &format)
{
    ComparisonTable table;
    ComparisonRow mixed = ComparisonRow::fromEvaluation(QStringLiteral("Randomised"), QStringLiteral("Mix"), report.evaluation);
    mixed.init = report.request.starts.empty() ? startModeName(report.request.scenario.start) : QStringLiteral("given");
    table.addRow(mixed);
    for (int which = 0; which < 2; ++which) {
        ComparisonRow row;
        row.method = QStringLiteral("Planner");
        row.losLabel = which == 0 ? QStringLiteral("Plan") : QStringLiteral("Bound");
        row.init = mixed.init;
        row.agents = report.request.scenario.agents;
        row.episodes = report.deterministic.empty() ? 1 : static_cast<int>(report.deterministic.front().plans.size());
        for (const PlanReport &r : report.deterministic) {
            const auto k = std::find(CoverageMetrics::kPsi.begin(), CoverageMetrics::kPsi.end(), r.request.plan.psi);
            if (k == CoverageMetrics::kPsi.end() || r.plans.front().topSize == 0)
                continue;
            row.w[static_cast<size_t>(k - CoverageMetrics::kPsi.begin())] = CoverageMetrics::roundTo(which == 0 ? r.meanW() : r.meanBoundW(), 3);
        }
        row.entropy = which == 0 && !report.deterministic.empty() ? report.deterministic.front().evaluation.coverage.entropyPaper : 0.0;
        table.addRow(row);
    }
    QString text = table.text(format == QLatin1String("csv")     ? ComparisonTable::Format::Csv
                              : format == QLatin1String("latex") ? ComparisonTable::Format::Latex
                                                                 : ComparisonTable::Format::Markdown);
    const std::vector<double> expected = report.expectedCoverage(), required = report.requiredCoverage();
    const bool oneSet = report.sets.size() == 1;
    if (oneSet)
        text += QStringLiteral("positional predictability: randomised %1 over %2 episodes (expected %3), deterministic plan %4\n")
                    .arg(report.predictability, 0, 'f', 3)
                    .arg(report.draws.size())
                    .arg(report.sets.front().mixture.predictability, 0, 'f', 3)
                    .arg(report.deterministicPredictability, 0, 'f', 3);
    else
        text += QStringLiteral("positional predictability: randomised %1 over %2 episodes, deterministic plans %3\n")
                    .arg(report.predictability, 0, 'f', 3)
                    .arg(report.draws.size())
                    .arg(report.deterministicPredictability, 0, 'f', 3);
    text += QStringLiteral("entropy rate: randomised %1 nats per step%2, deterministic plan %3\n")
                .arg(report.entropyRate, 0, 'f', 3)
                .arg(oneSet ? QStringLiteral(" (expected %1)").arg(report.sets.front().mixture.entropyRate, 0, 'f', 3) : QString())
                .arg(report.deterministicEntropyRate, 0, 'f', 3);
    QStringList constraint;
    for (size_t j = 0; j < required.size(); ++j)
        constraint << QStringLiteral("W%1 %2 >= %3").arg(report.request.config.psi[j]).arg(expected[j], 0, 'f', 3).arg(required[j], 0, 'f', 3);
    const auto met = std::count_if(report.sets.begin(), report.sets.end(), [](const RandomisedStartSet &set) { return set.mixture.constraintMet; });
    text += QStringLiteral("expected coverage%1: %2 (target %3 x bound): %4\n")
                .arg(oneSet ? QString() : QStringLiteral(", mean over %1 start sets").arg(report.sets.size()))
                .arg(constraint.join(QStringLiteral(", ")))
                .arg(report.request.config.target)
                .arg(report.constraintMet() ? QStringLiteral("met")
                     : oneSet              ? QStringLiteral("NOT met")
                                           : QStringLiteral("NOT met in %1 of %2 start sets").arg(static_cast<qsizetype>(report.sets.size()) - met).arg(report.sets.size()));
    int support = 0;
    for (const RandomisedStartSet &set : report.sets)
        support += set.mixture.support;
    text += QStringLiteral("pool: %1 distinct plans%2 from %3 restarts%4, %5 with weight; %6 s pool, %7 s distribution, %8 s deterministic plans\n")
                .arg(report.poolSize())
                .arg(oneSet ? QString() : QStringLiteral(" in %1 start sets").arg(report.sets.size()))
                .arg(report.restarts())
                .arg(report.poolTimeLimited() ? QStringLiteral(" (time cap reached)") : QString())
                .arg(support)
                .arg(report.poolSeconds, 0, 'f', 2)
                .arg(report.mixtureSeconds, 0, 'f', 2)
                .arg(report.deterministicSeconds, 0, 'f', 2);
    return text;
}

int PlanCommand::runRandomised(const QStringList &args)
{
    QTextStream out(stdout);
    QTextStream err(stderr);
    if (args.contains(QLatin1String("--help")) || args.contains(QLatin1String("-h"))) {
        out << randomisedUsage();
        return 0;
    }
    try {
        RandomisedPlanRequest request;
        request.scenario.start = StartMode::Best;
        RandomisedPlanConfig &config = request.config;
        QString cellsPath, startsPath, jsonPath, runsPath, table = QStringLiteral("md");
        bool initGiven = false, agentsGiven = false;
        std::vector<double> tradeOffTargets;
        for (int k = 0; k < args.size(); ++k) {
            const QString a = args[k];
            if (a == QLatin1String("--init"))
                initGiven = true;
            if (a == QLatin1String("--agents"))
                agentsGiven = true;
            if (EvaluateCommand::parseScenarioFlag(args, k, request.scenario))
                continue;
            if (a == QLatin1String("--cells"))
                cellsPath = EvaluateCommand::takeValue(args, k);
            else if (a == QLatin1String("--starts"))
                startsPath = EvaluateCommand::takeValue(args, k);
            else if (a == QLatin1String("--episodes"))
                request.episodes = EvaluateCommand::toInt(a, EvaluateCommand::takeValue(args, k), 1);
            else if (a == QLatin1String("--seed"))
                request.seed = static_cast<uint64_t>(EvaluateCommand::toInt(a, EvaluateCommand::takeValue(args, k), 0));
            else if (a == QLatin1String("--target")) {
                config.target = EvaluateCommand::toNumber(a, EvaluateCommand::takeValue(args, k));
                if (!(config.target >= 0.0 && config.target <= 1.0))
                    throw PatrolError(QStringLiteral("--target: expected a fraction 0..1, got %1").arg(config.target));
            } else if (a == QLatin1String("--psi"))
                config.psi = parsePsiList(EvaluateCommand::takeValue(args, k));
            else if (a == QLatin1String("--pool"))
                config.pool = EvaluateCommand::toInt(a, EvaluateCommand::takeValue(args, k), 1);
            else if (a == QLatin1String("--pool-seconds"))
                config.poolSeconds = EvaluateCommand::toNumber(a, EvaluateCommand::takeValue(args, k));
            else if (a == QLatin1String("--candidates"))
                config.candidates = EvaluateCommand::toInt(a, EvaluateCommand::takeValue(args, k), 1);
            else if (a == QLatin1String("--diversity"))
                config.diversity = EvaluateCommand::toNumber(a, EvaluateCommand::takeValue(args, k));
            else if (a == QLatin1String("--objective"))
                config.objective = mixtureObjectiveFromName(EvaluateCommand::takeValue(args, k));
            else if (a == QLatin1String("--no-wander"))
                config.wander = false;
            else if (a == QLatin1String("--convention"))
                config.convention = planConventionFromName(EvaluateCommand::takeValue(args, k));
            else if (a == QLatin1String("--json"))
                jsonPath = EvaluateCommand::takeValue(args, k);
            else if (a == QLatin1String("--runs"))
                runsPath = EvaluateCommand::takeValue(args, k);
            else if (a == QLatin1String("--table"))
                table = EvaluateCommand::takeValue(args, k);
            else if (a == QLatin1String("--trade-off"))
                tradeOffTargets = parseFractionList(a, EvaluateCommand::takeValue(args, k));
            else
                throw PatrolError(QStringLiteral("%1: unknown option (see patrol plan --randomised --help)").arg(a));
        }
        if (cellsPath.isEmpty())
            throw PatrolError(QStringLiteral("--cells: the cell table is required"));
        if (!agentsGiven)
            throw PatrolError(QStringLiteral("--agents: the number of patrols is required"));
        if (!initGiven && startsPath.isEmpty())
            throw PatrolError(QStringLiteral("--init: expected best, random or hybrid (or give --starts)"));
        if (table != QLatin1String("md") && table != QLatin1String("csv") && table != QLatin1String("latex"))
            throw PatrolError(QStringLiteral("--table: expected md, csv or latex, got \"%1\"").arg(table));
        config.validate();
        if (!initGiven)
            request.scenario.start = StartMode::Random; // given starts: no best-start limit of 30 patrols
        const CellTable cells = CellTable::readJsonl(cellsPath);
        const PatrolGraph graph(cells, request.scenario.skipEdgesTowardNodeZero);
        request.scenario.validate(graph.zoneNodeCount());
        if (!startsPath.isEmpty()) {
            const auto sets = EvaluateCommand::readStarts(startsPath, request.scenario.agents, graph.nodeCount());
            if (sets.size() != 1)
                throw PatrolError(QStringLiteral("--starts: %1: expected one set of starts (the pool shares them), got %2").arg(startsPath).arg(sets.size()));
            request.starts = sets.front();
        }

        Feedback feedback;
        const bool tty = isatty(fileno(stderr)) != 0;
        bool drawn = false;
        feedback.setProgressCallback([&](double p) {
            if (!tty)
                return;
            std::fprintf(stderr, "\rplanning %3d%%", static_cast<int>(p + 0.5));
            std::fflush(stderr);
            drawn = true;
        });
        const RandomisedPlanReport report = RandomisedPlanner::plan(graph, request, &feedback);
        if (drawn)
            std::fprintf(stderr, "\r%20s\r", "");
        out << formatRandomisedTable(report, table);
        std::vector<TradeOffPoint> tradeOff;
        if (!tradeOffTargets.empty()) {
            tradeOff = RandomisedPlanner::tradeOff(graph, report, tradeOffTargets);
            out << formatTradeOff(tradeOff);
        }
        if (!jsonPath.isEmpty()) {
            QJsonObject o = report.toJson();
            if (!tradeOff.empty()) {
                QJsonArray points;
                for (const TradeOffPoint &p : tradeOff)
                    points.append(p.toJson());
                o.insert(QStringLiteral("trade_off"), points);
            }
            o.insert(QStringLiteral("cells"), cellsPath);
            o.insert(QStringLiteral("scenario"), request.scenario.toJson());
            writeJsonFile(QStringLiteral("--json"), jsonPath, o);
        }
        if (!runsPath.isEmpty()) {
            QJsonObject o = report.evaluation.runsJson();
            o.insert(QStringLiteral("cells"), cellsPath);
            o.insert(QStringLiteral("randomised_plan"), config.toJson());
            writeJsonFile(QStringLiteral("--runs"), runsPath, o);
        }
        return 0;
    } catch (const PatrolError &e) {
        err << "patrol plan: " << e.message() << "\n";
        return 1;
    }
}

std::vector<double> PlanCommand::parseFractionList(const QString &flag, const QString &text)
{
    std::vector<double> values;
    for (const QString &part : text.split(QLatin1Char(','))) {
        const double v = EvaluateCommand::toNumber(flag, part.trimmed());
        if (!(v >= 0.0 && v <= 1.0))
            throw PatrolError(QStringLiteral("%1: expected fractions 0..1, got \"%2\"").arg(flag, part));
        values.push_back(v);
    }
    return values;
}

std::vector<int> PlanCommand::parsePsiList(const QString &text)
{
    std::vector<int> psi;
    for (const QString &part : text.split(QLatin1Char(','))) {
        const int v = EvaluateCommand::toInt(QStringLiteral("--psi"), part.trimmed(), 1);
        if (v > 100)
            throw PatrolError(QStringLiteral("--psi: expected percentages 1..100, got \"%1\"").arg(part));
        if (std::find(psi.begin(), psi.end(), v) != psi.end())
            throw PatrolError(QStringLiteral("--psi: %1 is listed twice").arg(v));
        psi.push_back(v);
    }
    return psi;
}

QString PlanCommand::formatTable(const std::vector<PlanReport> &reports, const QString &format)
{
    ComparisonTable table;
    for (int which = 0; which < 2; ++which) {
        ComparisonRow row;
        row.method = QStringLiteral("Planner");
        row.losLabel = which == 0 ? QStringLiteral("Plan") : QStringLiteral("Bound");
        const PlanRequest &request = reports.front().request;
        row.init = request.starts.empty() ? startModeName(request.scenario.start) : QStringLiteral("given");
        row.agents = request.scenario.agents;
        row.episodes = request.episodeCount();
        for (const PlanReport &r : reports) {
            const auto k = std::find(CoverageMetrics::kPsi.begin(), CoverageMetrics::kPsi.end(), r.request.plan.psi);
            if (k == CoverageMetrics::kPsi.end() || r.plans.front().topSize == 0)
                continue;
            const size_t column = static_cast<size_t>(k - CoverageMetrics::kPsi.begin());
            row.w[column] = CoverageMetrics::roundTo(which == 0 ? r.meanW() : r.meanBoundW(), 3);
        }
        // The plan's entropy is that of the first psi's walks; a bound has none.
        row.entropy = which == 0 ? reports.front().evaluation.coverage.entropyPaper : 0.0;
        table.addRow(row);
    }
    QString text = table.text(format == QLatin1String("csv")     ? ComparisonTable::Format::Csv
                              : format == QLatin1String("latex") ? ComparisonTable::Format::Latex
                                                                 : ComparisonTable::Format::Markdown);
    for (const PlanReport &r : reports) {
        const PlanResult &first = r.plans.front();
        const bool top = r.request.plan.objective == PlanObjective::Top;
        text += QStringLiteral("psi %1: covered %2 of %3 Top nodes%4, bound %5 (%6), gap %7 %, %8\n")
                    .arg(r.request.plan.psi)
                    .arg(r.plans.size() == 1 ? QString::number(first.covered) : QString::number(r.meanCovered(), 'f', 2))
                    .arg(first.topSize)
                    .arg(top ? QString() : QStringLiteral(" (sigma %1)").arg(r.meanValue(), 0, 'f', 1))
                    .arg(top && r.plans.size() == 1 ? QString::number(r.meanBound()) : QString::number(r.meanBound(), 'f', 2))
                    .arg(planBoundKindName(r.boundKind()))
                    .arg(100.0 * r.gap(), 0, 'f', 1)
                    .arg(r.allOptimal() ? QStringLiteral("optimal") : QStringLiteral("not proven optimal"));
    }
    return text;
}

int PlanCommand::run(const QStringList &args)
{
    QTextStream out(stdout);
    QTextStream err(stderr);
    if (args.contains(QLatin1String("--help")) || args.contains(QLatin1String("-h"))) {
        out << usage();
        return 0;
    }
    if (args.contains(QLatin1String("--randomised"))) {
        QStringList rest = args;
        rest.removeAll(QStringLiteral("--randomised"));
        return runRandomised(rest);
    }
    try {
        ScenarioConfig scenario;
        scenario.start = StartMode::Best;
        PlanConfig plan;
        QString cellsPath, startsPath, jsonPath, runsPath, table = QStringLiteral("md");
        std::vector<int> psiList(CoverageMetrics::kPsi.begin(), CoverageMetrics::kPsi.end());
        std::optional<int> episodes;
        bool initGiven = false, agentsGiven = false;
        uint64_t seed = 1;
        for (int k = 0; k < args.size(); ++k) {
            const QString a = args[k];
            if (a == QLatin1String("--init"))
                initGiven = true;
            if (a == QLatin1String("--agents"))
                agentsGiven = true;
            if (EvaluateCommand::parseScenarioFlag(args, k, scenario))
                continue;
            if (a == QLatin1String("--cells"))
                cellsPath = EvaluateCommand::takeValue(args, k);
            else if (a == QLatin1String("--starts"))
                startsPath = EvaluateCommand::takeValue(args, k);
            else if (a == QLatin1String("--episodes"))
                episodes = EvaluateCommand::toInt(a, EvaluateCommand::takeValue(args, k), 1);
            else if (a == QLatin1String("--seed"))
                seed = static_cast<uint64_t>(EvaluateCommand::toInt(a, EvaluateCommand::takeValue(args, k), 0));
            else if (a == QLatin1String("--psi"))
                psiList = parsePsiList(EvaluateCommand::takeValue(args, k));
            else if (a == QLatin1String("--objective"))
                plan.objective = planObjectiveFromName(EvaluateCommand::takeValue(args, k));
            else if (a == QLatin1String("--convention"))
                plan.convention = planConventionFromName(EvaluateCommand::takeValue(args, k));
            else if (a == QLatin1String("--seconds")) {
                plan.seconds = EvaluateCommand::toNumber(a, EvaluateCommand::takeValue(args, k));
                if (plan.seconds <= 0)
                    throw PatrolError(QStringLiteral("--seconds: expected a positive number of seconds, got %1").arg(plan.seconds));
            } else if (a == QLatin1String("--iterations"))
                plan.searchIterations = EvaluateCommand::toInt(a, EvaluateCommand::takeValue(args, k), 0);
            else if (a == QLatin1String("--bound-iterations"))
                plan.boundIterations = EvaluateCommand::toInt(a, EvaluateCommand::takeValue(args, k), 0);
            else if (a == QLatin1String("--ng")) {
                plan.ngSize = EvaluateCommand::toInt(a, EvaluateCommand::takeValue(args, k), 0);
                if (plan.ngSize > 12)
                    throw PatrolError(QStringLiteral("--ng: expected an integer 0..12, got %1").arg(plan.ngSize));
            } else if (a == QLatin1String("--json"))
                jsonPath = EvaluateCommand::takeValue(args, k);
            else if (a == QLatin1String("--runs"))
                runsPath = EvaluateCommand::takeValue(args, k);
            else if (a == QLatin1String("--table"))
                table = EvaluateCommand::takeValue(args, k);
            else
                throw PatrolError(QStringLiteral("%1: unknown option (see patrol plan --help)").arg(a));
        }
        if (cellsPath.isEmpty())
            throw PatrolError(QStringLiteral("--cells: the cell table is required"));
        if (!agentsGiven)
            throw PatrolError(QStringLiteral("--agents: the number of patrols is required"));
        if (!initGiven && startsPath.isEmpty())
            throw PatrolError(QStringLiteral("--init: expected best or random (or give --starts)"));
        if (table != QLatin1String("md") && table != QLatin1String("csv") && table != QLatin1String("latex"))
            throw PatrolError(QStringLiteral("--table: expected md, csv or latex, got \"%1\"").arg(table));
        if (!runsPath.isEmpty() && psiList.size() != 1)
            throw PatrolError(QStringLiteral("--runs: the walks differ per psi: plan one psi (--psi N) to write them"));
        if (!initGiven)
            scenario.start = StartMode::Random; // given starts: no best-start limit of 30 patrols
        const CellTable cells = CellTable::readJsonl(cellsPath);
        const PatrolGraph graph(cells, scenario.skipEdgesTowardNodeZero);
        scenario.validate(graph.zoneNodeCount());

        PlanRequest request;
        request.scenario = scenario;
        request.seed = seed;
        request.episodes = episodes ? *episodes : (scenario.start == StartMode::Best ? 1 : 100);
        if (!startsPath.isEmpty())
            request.starts = EvaluateCommand::readStarts(startsPath, scenario.agents, graph.nodeCount());
        plan.seed = seed;

        Feedback feedback;
        const bool tty = isatty(fileno(stderr)) != 0;
        bool drawn = false;
        feedback.setProgressCallback([&](double p) {
            if (!tty)
                return;
            std::fprintf(stderr, "\rplanning %3d%%", static_cast<int>(p + 0.5));
            std::fflush(stderr);
            drawn = true;
        });
        std::vector<PlanReport> reports;
        const int count = static_cast<int>(psiList.size());
        for (int j = 0; j < count; ++j) {
            request.plan = plan;
            request.plan.psi = psiList[static_cast<size_t>(j)];
            auto stage = feedback.child(100.0 * j / count, 100.0 * (j + 1) / count);
            reports.push_back(PatrolPlanner::plan(graph, request, stage.get()));
        }
        if (drawn)
            std::fprintf(stderr, "\r%20s\r", "");

        out << formatTable(reports, table);
        if (!jsonPath.isEmpty()) {
            QJsonArray plans;
            for (const PlanReport &r : reports)
                plans.append(r.toJson());
            QJsonObject o;
            o.insert(QStringLiteral("cells"), cellsPath);
            o.insert(QStringLiteral("scenario"), scenario.toJson());
            o.insert(QStringLiteral("seed"), QString::number(seed));
            o.insert(QStringLiteral("episodes"), request.episodeCount());
            o.insert(QStringLiteral("given_starts"), !request.starts.empty());
            o.insert(QStringLiteral("plan"), plan.toJson());
            o.insert(QStringLiteral("plans"), plans);
            writeJsonFile(QStringLiteral("--json"), jsonPath, o);
        }
        if (!runsPath.isEmpty()) {
            QJsonObject o = reports.front().evaluation.runsJson();
            o.insert(QStringLiteral("cells"), cellsPath);
            o.insert(QStringLiteral("plan"), reports.front().request.plan.toJson());
            writeJsonFile(QStringLiteral("--runs"), runsPath, o);
        }
        return 0;
    } catch (const PatrolError &e) {
        err << "patrol plan: " << e.message() << "\n";
        return 1;
    }
}

} // namespace patrol::cli
