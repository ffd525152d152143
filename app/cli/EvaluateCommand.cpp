#include "EvaluateCommand.h"

#include "CellTable.h"
#include "OutputSet.h"
#include "FlagValues.h"
#include "PatrolError.h"
#include "SafeWrite.h"
#include "env/PatrolGraph.h"
#include "eval/PolicyChoice.h"
#include "learn/TrainedPolicy.h"
#include "learn/Trainer.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTextStream>

#include <cmath>

namespace patrol::cli {

PolicySpec EvaluateCommand::policySpec(const QString &policy, const QString &checkpoint, bool best, bool argmax)
{
    if (policy == QLatin1String("greedy") || policy == QLatin1String("random") || !QFileInfo(policy).isDir()) {
        if (!checkpoint.isEmpty() || best || argmax)
            throw PatrolError(QStringLiteral("--policy %1: --checkpoint, --best and --argmax need a trained run folder").arg(policy));
        if (policy == QLatin1String("greedy"))
            return PolicySpec::greedy();
        if (policy == QLatin1String("random"))
            return PolicySpec::random();
        throw PatrolError(QStringLiteral("--policy: unknown policy \"%1\": expected greedy, random or a trained run folder").arg(policy));
    }
    if (best && !checkpoint.isEmpty())
        throw PatrolError(QStringLiteral("--best: give either --best or --checkpoint FILE, not both"));
    PolicySpec spec = PolicySpec::trained(policy, best ? RunCheckpoint::Best : RunCheckpoint::Latest, argmax);
    spec.checkpoint = checkpoint;
    return spec;
}

QString EvaluateCommand::usage()
{
    return QStringLiteral(
        "Usage: patrol evaluate --cells cells.jsonl --policy greedy|random|RUN_DIR [options]\n"
        "  --checkpoint FILE     with a trained RUN_DIR: this checkpoint instead of RUN_DIR/checkpoint.pt\n"
        "  --best                with a trained RUN_DIR: RUN_DIR/best.pt, the run's best periodic evaluation\n"
        "  --argmax              with a trained RUN_DIR: most probable action instead of sampling\n"
        "  --force               with a trained RUN_DIR: go on (with a warning) when the checkpoint was trained on other cells\n"
        "  --agents N            patrols (5)\n"
        "  --los L               line of sight (3; the greedy always uses 6)\n"
        "  --init best|random|hybrid   start positions (random)\n"
        "  --episodes S          episodes (100; greedy from the best start: 1)\n"
        "  --seed K              episode k's generator is seeded from (K, k) by SplitMix64 (1)\n"
        "  --starts starts.json  start nodes per episode: a JSON list of lists\n"
        "  --nu -25 --alpha 5 --eta 10 [--alpha-plus 10*alpha] [--phi 10]   reward parameters\n"
        "  --no-skip-node-zero   keep edges towards node 0 (model-spec §1.6 quirk off)\n"
        "  --batch E             episodes stepped together (100; results do not depend on it)\n"
        "  --json metrics.json   rounded W, W_raw, entropies, crimes surveilled, PAI*, Top sizes, spread\n"
        "  --runs runs.json      starts and routes of every episode\n"
        "                        (--json - or --runs -: to the standard output; the table row then\n"
        "                        goes to the standard error)\n"
        "  --table md|csv|latex  layout of the printed row (md)\n");
}

QString EvaluateCommand::takeValue(const QStringList &args, int &k)
{
    return takeFlagValue(args, k);
}

int EvaluateCommand::toInt(const QString &flag, const QString &text, int minimum)
{
    return flagInt(flag, text, minimum);
}

double EvaluateCommand::toNumber(const QString &flag, const QString &text)
{
    return flagNumber(flag, text);
}

bool EvaluateCommand::parseScenarioFlag(const QStringList &args, int &k, ScenarioConfig &s)
{
    const QString a = args[k];
    if (a == QLatin1String("--agents"))
        s.agents = toInt(a, takeValue(args, k), -1000000);
    else if (a == QLatin1String("--los"))
        s.lineOfSight = toInt(a, takeValue(args, k), -1000000);
    else if (a == QLatin1String("--init"))
        s.start = startModeFromName(takeValue(args, k), QStringLiteral("--init"));
    else if (a == QLatin1String("--nu"))
        s.nu = toNumber(a, takeValue(args, k));
    else if (a == QLatin1String("--alpha"))
        s.alpha = toNumber(a, takeValue(args, k));
    else if (a == QLatin1String("--alpha-plus"))
        s.alphaPlus = toNumber(a, takeValue(args, k));
    else if (a == QLatin1String("--eta"))
        s.eta = toNumber(a, takeValue(args, k));
    else if (a == QLatin1String("--phi"))
        s.phi = toNumber(a, takeValue(args, k));
    else if (a == QLatin1String("--no-skip-node-zero"))
        s.skipEdgesTowardNodeZero = false;
    else
        return false;
    return true;
}

QJsonArray EvaluateCommand::readJsonList(const QString &flag, const QString &path, const QString &expected)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        throw PatrolError(QStringLiteral("%1 %2: cannot read the file: %3").arg(flag, path, file.errorString()));
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &error);
    if (error.error != QJsonParseError::NoError)
        throw PatrolError(QStringLiteral("%1 %2: not JSON (%3)").arg(flag, path, error.errorString()));
    if (!doc.isArray() || doc.array().isEmpty())
        throw PatrolError(QStringLiteral("%1 %2: expected %3").arg(flag, path, expected));
    return doc.array();
}

std::vector<std::vector<int>> EvaluateCommand::readStarts(const QString &path, int agents, int nodes)
{
    const QJsonArray episodes = readJsonList(QStringLiteral("--starts"), path, QStringLiteral("a non-empty list of lists of node ids, one list per episode"));
    std::vector<std::vector<int>> starts;
    for (qsizetype e = 0; e < episodes.size(); ++e) {
        const QJsonArray row = episodes[e].toArray();
        if (!episodes[e].isArray() || row.size() != agents)
            throw PatrolError(QStringLiteral("--starts %1: episode %2 must be a list of %3 node ids (one per agent)").arg(path).arg(e).arg(agents));
        std::vector<int> s;
        for (qsizetype i = 0; i < row.size(); ++i) {
            const double v = row[i].toDouble(-1.0);
            if (!row[i].isDouble() || v != std::floor(v) || v < 0 || v >= nodes)
                throw PatrolError(QStringLiteral("--starts %1: episode %2, agent %3: expected a node id 0..%4").arg(path).arg(e).arg(i).arg(nodes - 1));
            s.push_back(static_cast<int>(v));
        }
        starts.push_back(std::move(s));
    }
    return starts;
}

QString EvaluateCommand::formatRow(const EvaluationResult &result, const QString &losLabel, const QString &format, bool header)
{
    QStringList cells{losLabel, startModeName(result.scenario.start), QString::number(result.scenario.agents)};
    for (int psi : CoverageMetrics::kPsi) {
        const PsiCoverage *p = result.coverage.find(psi);
        cells << (p && p->w ? QString::number(*p->w, 'f', 3) : QStringLiteral("n/a"));
    }
    cells << QString::number(result.coverage.entropyPaper, 'f', 2) << QString::number(result.coverage.entropyNormalised, 'f', 3);
    const QStringList names{QStringLiteral("LoS"), QStringLiteral("Init"), QStringLiteral("N"), QStringLiteral("W3"),
                            QStringLiteral("W5"), QStringLiteral("W10"), QStringLiteral("W20"), QStringLiteral("Entropy"),
                            QStringLiteral("Norm. entropy")};
    QString text;
    if (format == QLatin1String("csv")) {
        if (header)
            text += names.join(QLatin1Char(',')) + QLatin1Char('\n');
        text += cells.join(QLatin1Char(',')) + QLatin1Char('\n');
    } else if (format == QLatin1String("latex")) {
        if (header)
            text += names.join(QStringLiteral(" & ")) + QStringLiteral(" \\\\\n\\hline\n");
        text += cells.join(QStringLiteral(" & ")) + QStringLiteral(" \\\\\n");
    } else if (format == QLatin1String("md")) {
        if (header)
            text += QStringLiteral("| ") + names.join(QStringLiteral(" | ")) + QStringLiteral(" |\n|---|---|---|---|---|---|---|---|---|\n");
        text += QStringLiteral("| ") + cells.join(QStringLiteral(" | ")) + QStringLiteral(" |\n");
    } else {
        throw PatrolError(QStringLiteral("--table: expected md, csv or latex, got \"%1\"").arg(format));
    }
    return text;
}

void writeJsonFile(const QString &flag, const QString &path, const QJsonObject &object)
{
    OutputSet outputs;
    outputs.add(path, QJsonDocument(object).toJson(QJsonDocument::Indented), QStringLiteral("%1 %2: cannot write").arg(flag, path));
    outputs.commit();
}

int EvaluateCommand::run(const QStringList &args)
{
    QTextStream out(stdout);
    QTextStream err(stderr);
    if (args.contains(QLatin1String("--help")) || args.contains(QLatin1String("-h"))) {
        out << usage();
        return 0;
    }
    try {
        ScenarioConfig scenario;
        QString cellsPath, policyName = QStringLiteral("greedy"), startsPath, jsonPath, runsPath, table = QStringLiteral("md");
        std::optional<int> episodes;
        QString checkpoint;
        bool best = false, argmax = false, force = false;
        uint64_t seed = 1;
        int batch = 100;
        for (int k = 0; k < args.size(); ++k) {
            const QString a = args[k];
            if (parseScenarioFlag(args, k, scenario))
                continue;
            if (a == QLatin1String("--cells"))
                cellsPath = takeValue(args, k);
            else if (a == QLatin1String("--policy"))
                policyName = takeValue(args, k);
            else if (a == QLatin1String("--checkpoint"))
                checkpoint = takeValue(args, k);
            else if (a == QLatin1String("--argmax"))
                argmax = true;
            else if (a == QLatin1String("--best"))
                best = true;
            else if (a == QLatin1String("--force"))
                force = true;
            else if (a == QLatin1String("--episodes"))
                episodes = toInt(a, takeValue(args, k), 1);
            else if (a == QLatin1String("--seed"))
                seed = static_cast<uint64_t>(toInt(a, takeValue(args, k), 0));
            else if (a == QLatin1String("--starts"))
                startsPath = takeValue(args, k);
            else if (a == QLatin1String("--batch"))
                batch = toInt(a, takeValue(args, k), 1);
            else if (a == QLatin1String("--json"))
                jsonPath = takeValue(args, k);
            else if (a == QLatin1String("--runs"))
                runsPath = takeValue(args, k);
            else if (a == QLatin1String("--table"))
                table = takeValue(args, k);
            else
                throw PatrolError(QStringLiteral("%1: unknown option (see patrol evaluate --help)").arg(a));
        }
        if (cellsPath.isEmpty())
            throw PatrolError(QStringLiteral("--cells: the cell table is required"));
        if (table != QLatin1String("md") && table != QLatin1String("csv") && table != QLatin1String("latex"))
            throw PatrolError(QStringLiteral("--table: expected md, csv or latex, got \"%1\"").arg(table));
        const PolicySpec spec = policySpec(policyName, checkpoint, best, argmax);
        QStringList notes;
        const CellTable cells = CellTable::readJsonl(cellsPath, &notes);
        const PatrolGraph graph(cells, scenario.skipEdgesTowardNodeZero);
        std::optional<PolicyChoice> choice;
        try {
            choice = PolicyChoice::resolve(spec, scenario, graph);
        } catch (const PatrolError &e) {
            throw PatrolError(QStringLiteral("--policy %1").arg(e.message()));
        }
        choice->scenario.validate(graph.zoneNodeCount());
        if (const auto *trained = dynamic_cast<const TrainedPolicy *>(choice->policy.get())) {
            const CheckpointState &state = trained->checkpointState();
            if (!state.notice.isEmpty())
                err << "patrol evaluate: notice: " << state.notice << "\n";
            // The same check as `train --resume`: a policy trained on other cells plays a city it
            // has never seen, and its numbers would be reported as if it had.
            const QString trainedOn = state.extra.value(QStringLiteral("cells_sha256")).toString();
            const QString given = Trainer::cellsSha256(cellsPath);
            if (trainedOn != given) {
                const QString message = QStringLiteral("--policy %1: the checkpoint's field \"cells_sha256\" is %2 but --cells %3 has %4 "
                                                       "(trained on other cells; --force to evaluate anyway)")
                                            .arg(spec.runDir, trainedOn.isEmpty() ? QStringLiteral("missing") : trainedOn, cellsPath, given);
                if (!force)
                    throw PatrolError(message);
                err << "patrol evaluate: warning: " << message << "\n";
                err.flush();
            }
        }

        EvaluationRequest request = choice->evaluationRequest(seed, 100);
        if (episodes)
            request.episodes = *episodes;
        request.batch = batch;
        if (!startsPath.isEmpty())
            request.starts = readStarts(startsPath, scenario.agents, graph.nodeCount());
        const EvaluationResult result = EvaluationRunner::run(graph, request, *choice->policy);

        // --json and --runs are committed together; "-" puts one of them on the standard output,
        // and the table row then goes to the standard error.
        OutputSet outputs;
        if (!jsonPath.isEmpty()) {
            QJsonObject o = result.toJson();
            o.insert(QStringLiteral("los_label"), choice->losLabel);
            o.insert(QStringLiteral("cells"), cellsPath);
            outputs.add(jsonPath, QJsonDocument(o).toJson(QJsonDocument::Indented), QStringLiteral("--json %1: cannot write").arg(jsonPath));
        }
        if (!runsPath.isEmpty()) {
            QJsonObject o = result.runsJson();
            o.insert(QStringLiteral("cells"), cellsPath);
            outputs.add(runsPath, QJsonDocument(o).toJson(QJsonDocument::Indented), QStringLiteral("--runs %1: cannot write").arg(runsPath));
        }
        (outputs.writesStandardOutput() ? err : out) << formatRow(result, choice->losLabel, table, true);
        if (request.episodeCount() != request.entropyEpisodes && result.coverage.entropyPaper != 0.0)
            err << "patrol evaluate: note: Entropy is the paper's value, which divides by " << request.entropyEpisodes
                << " episodes (model-spec 6.3) and is an entropy only for " << request.entropyEpisodes << " of them; with "
                << request.episodeCount() << " episodes read Norm. entropy (route occurrences over the zone, divided by ln |C|: 0..1)\n";
        out.flush();
        err.flush();
        outputs.commit();
        // Notices only once the command succeeded: a failure stays one line.
        for (const QString &note : notes)
            err << "patrol evaluate: notice: " << note << "\n";
        return 0;
    } catch (const PatrolError &e) {
        err << "patrol evaluate: " << e.message() << "\n";
        return 1;
    }
}

} // namespace patrol::cli
