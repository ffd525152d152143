#include "TraceCommand.h"

#include "CellTable.h"
#include "EvaluateCommand.h"
#include "PatrolError.h"
#include "env/BatchedPatrolEnv.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTextStream>

#include <cmath>

namespace patrol::cli {

QString TraceCommand::usage()
{
    return QStringLiteral(
        "Usage: patrol trace --cells cells.jsonl --agents N --los L [--init best | --starts 12,40,7]\n"
        "                    [--nu -25] [--alpha 5] [--eta 10] --actions actions.json --out trace.json\n"
        "  --actions   a JSON list of steps, each a list of N direction codes 0..8 (actions[t][agent])\n"
        "  --out       the trace: start state and every step's positions, observations, masks,\n"
        "              cooperative and individual rewards and done flags\n");
}

std::vector<std::vector<int>> TraceCommand::readActions(const QString &path, int agents, int steps)
{
    const QJsonArray rows = EvaluateCommand::readJsonList(QStringLiteral("--actions"), path,
                                                         QStringLiteral("a non-empty list of steps, each a list of %1 actions").arg(agents));
    if (rows.size() > steps)
        throw PatrolError(QStringLiteral("--actions %1: %2 steps, but an episode has at most T = %3").arg(path).arg(rows.size()).arg(steps));
    std::vector<std::vector<int>> actions;
    for (qsizetype t = 0; t < rows.size(); ++t) {
        const QJsonArray row = rows[t].toArray();
        if (!rows[t].isArray() || row.size() != agents)
            throw PatrolError(QStringLiteral("--actions %1: step %2 must be a list of %3 actions (one per agent)").arg(path).arg(t).arg(agents));
        std::vector<int> a;
        for (qsizetype i = 0; i < row.size(); ++i) {
            const double v = row[i].toDouble(-1.0);
            if (!row[i].isDouble() || v != std::floor(v) || v < 0 || v > 8)
                throw PatrolError(QStringLiteral("--actions %1: step %2, agent %3: expected a direction code 0..8").arg(path).arg(t).arg(i));
            a.push_back(static_cast<int>(v));
        }
        actions.push_back(std::move(a));
    }
    return actions;
}

namespace {

QJsonObject state(const BatchedPatrolEnv &env, const std::vector<float> &obs, const std::vector<float> &masks)
{
    const int n = env.agents(), d = env.observationSize();
    QJsonArray positions, obsRows, maskRows;
    for (int i = 0; i < n; ++i) {
        positions.append(env.positions()[i]);
        QJsonArray o, m;
        for (int k = 0; k < d; ++k)
            o.append(static_cast<int>(obs[static_cast<size_t>(i) * d + k]));
        for (int k = 0; k < 9; ++k)
            m.append(static_cast<int>(masks[static_cast<size_t>(i) * 9 + k]));
        obsRows.append(o);
        maskRows.append(m);
    }
    return {{QStringLiteral("positions"), positions}, {QStringLiteral("obs"), obsRows}, {QStringLiteral("mask"), maskRows}};
}

} // namespace

QJsonObject TraceCommand::traceCase(const PatrolGraph &graph, const ScenarioConfig &scenario, const std::vector<int> &starts,
                                    const std::vector<std::vector<int>> &actions)
{
    const int n = scenario.agents;
    BatchedPatrolEnv env(graph, scenario, 1, 1);
    std::vector<float> obs(static_cast<size_t>(n) * env.observationSize()), masks(static_cast<size_t>(n) * 9);
    std::vector<double> rewards(static_cast<size_t>(n));
    const EnvBuffers out{obs.data(), masks.data(), rewards.data()};
    if (!starts.empty()) {
        if (static_cast<int>(starts.size()) != n)
            throw PatrolError(QStringLiteral("--starts: %1 start nodes given, expected %2 (one per agent)").arg(starts.size()).arg(n));
        std::vector<int32_t> s(starts.begin(), starts.end());
        env.resetWithStarts(0, s.data(), out);
    } else {
        env.reset(0, out);
    }
    QJsonObject c;
    const QString init = starts.empty() ? startModeName(scenario.start) : QStringLiteral("given");
    c.insert(QStringLiteral("name"), QStringLiteral("N%1_L%2_%3").arg(n).arg(scenario.lineOfSight).arg(init));
    c.insert(QStringLiteral("agents"), n);
    c.insert(QStringLiteral("los"), scenario.lineOfSight);
    c.insert(QStringLiteral("init"), init);
    c.insert(QStringLiteral("params"), QJsonObject{{QStringLiteral("out_of_zone"), scenario.nu},
                                                   {QStringLiteral("reward_exploration"), scenario.alpha},
                                                   {QStringLiteral("normalizer_crimes"), scenario.eta}});
    c.insert(QStringLiteral("scenario"), scenario.toJson());
    QJsonArray actionRows;
    for (const auto &row : actions) {
        QJsonArray a;
        for (int v : row)
            a.append(v);
        actionRows.append(a);
    }
    c.insert(QStringLiteral("actions"), actionRows);
    c.insert(QStringLiteral("start"), state(env, obs, masks));
    QJsonArray steps;
    std::vector<int32_t> a(static_cast<size_t>(n));
    for (const auto &row : actions) {
        std::copy(row.begin(), row.end(), a.begin());
        env.step(a.data(), out);
        QJsonObject s = state(env, obs, masks);
        QJsonArray reward, individual, done;
        for (int i = 0; i < n; ++i) {
            reward.append(rewards[i]);
            individual.append(env.individualRewards()[i]);
            done.append(env.done());
        }
        s.insert(QStringLiteral("reward"), reward);
        s.insert(QStringLiteral("individual_reward"), individual);
        s.insert(QStringLiteral("done"), done);
        steps.append(s);
    }
    c.insert(QStringLiteral("steps"), steps);
    return c;
}

int TraceCommand::run(const QStringList &args)
{
    QTextStream out(stdout);
    QTextStream err(stderr);
    if (args.contains(QLatin1String("--help")) || args.contains(QLatin1String("-h"))) {
        out << usage();
        return 0;
    }
    try {
        ScenarioConfig scenario;
        scenario.start = StartMode::Best;
        QString cellsPath, actionsPath, outPath, startsText;
        for (int k = 0; k < args.size(); ++k) {
            const QString a = args[k];
            if (EvaluateCommand::parseScenarioFlag(args, k, scenario))
                continue;
            if (a == QLatin1String("--cells"))
                cellsPath = EvaluateCommand::takeValue(args, k);
            else if (a == QLatin1String("--actions"))
                actionsPath = EvaluateCommand::takeValue(args, k);
            else if (a == QLatin1String("--out"))
                outPath = EvaluateCommand::takeValue(args, k);
            else if (a == QLatin1String("--starts"))
                startsText = EvaluateCommand::takeValue(args, k);
            else
                throw PatrolError(QStringLiteral("%1: unknown option (see patrol trace --help)").arg(a));
        }
        if (cellsPath.isEmpty())
            throw PatrolError(QStringLiteral("--cells: the cell table is required"));
        if (actionsPath.isEmpty())
            throw PatrolError(QStringLiteral("--actions: the action file is required"));
        if (outPath.isEmpty())
            throw PatrolError(QStringLiteral("--out: the output file is required"));
        QStringList notes;
        const CellTable cells = CellTable::readJsonl(cellsPath, &notes);
        const PatrolGraph graph(cells, scenario.skipEdgesTowardNodeZero);
        std::vector<int> starts;
        if (!startsText.isEmpty()) {
            for (const QString &part : startsText.split(QLatin1Char(','))) {
                const int v = EvaluateCommand::toInt(QStringLiteral("--starts"), part.trimmed(), 0);
                if (v >= graph.nodeCount())
                    throw PatrolError(QStringLiteral("--starts: node %1 is not a node id 0..%2").arg(v).arg(graph.nodeCount() - 1));
                starts.push_back(v);
            }
            if (static_cast<int>(starts.size()) != scenario.agents)
                throw PatrolError(QStringLiteral("--starts: %1 start nodes given, expected %2 (one per agent)").arg(starts.size()).arg(scenario.agents));
        } else {
            scenario.validate(graph.zoneNodeCount());
        }
        const auto actions = readActions(actionsPath, scenario.agents, scenario.steps);
        const QJsonObject c = traceCase(graph, scenario, starts, actions);
        QJsonObject doc;
        doc.insert(QStringLiteral("source"), QStringLiteral("patrol trace " PATROL_VERSION));
        doc.insert(QStringLiteral("cells"), cellsPath);
        doc.insert(QStringLiteral("cases"), QJsonArray{c});
        writeJsonFile(QStringLiteral("--out"), outPath, doc);
        (outPath == QLatin1String("-") ? err : out) << "wrote " << actions.size() << " steps of " << scenario.agents << " agents to " << outPath << "\n";
        // Notices only once the command succeeded: a failure stays one line.
        for (const QString &note : notes)
            err << "patrol trace: notice: " << note << "\n";
        return 0;
    } catch (const PatrolError &e) {
        err << "patrol trace: " << e.message() << "\n";
        return 1;
    }
}

} // namespace patrol::cli
