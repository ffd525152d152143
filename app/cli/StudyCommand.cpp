#include "StudyCommand.h"

#include "CellTable.h"
#include "OutputSet.h"
#include "PatrolError.h"
#include "SafeWrite.h"
#include "env/PatrolGraph.h"
#include "eval/PatrolCountStudy.h"
#include "learn/RunFolder.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTextStream>

namespace patrol::cli {

namespace {

// A trained run: its scenario (config.json) fixes N and L; the study runs it at that N only.
StudyMethod trainedMethod(const QString &runDir)
{
    QJsonObject config;
    try {
        config = RunFolder(runDir).readConfig();
    } catch (const PatrolError &) {
        throw PatrolError(QStringLiteral("--policy %1: not a trained run folder (no readable config.json)").arg(runDir));
    }
    if (!config.value(QStringLiteral("scenario")).isObject())
        throw PatrolError(QStringLiteral("--policy %1: config.json has no \"scenario\" object").arg(runDir));
    const ScenarioConfig trained = ScenarioConfig::fromJson(config.value(QStringLiteral("scenario")).toObject());
    const QString algorithm = config.value(QStringLiteral("learn")).toObject().value(QStringLiteral("algorithm")).toString(QStringLiteral("policy"));
    const QString name = QStringLiteral("%1 L=%2 (%3)").arg(algorithm.toUpper()).arg(trained.lineOfSight).arg(QFileInfo(runDir).fileName());
    return StudyMethod::trained(name, runDir, trained);
}

} // namespace

QString StudyCommand::usage()
{
    return QStringLiteral(
        "Usage: patrol study --cells cells.jsonl [options]\n"
        "Coverage W3, W5, W10, W20 against the number of patrols N, for the greedy baseline (L = 6) and any\n"
        "trained runs (each at the N it was trained for), with the knee of every curve: the point farthest\n"
        "above the chord from the first to the last N, both axes scaled to [0, 1] (Kneedle).\n"
        "  --agents MIN..MAX     patrol counts (1..10); also a list (2,5,10) or a single N\n"
        "  --init best|random|best,random   start positions (best); both: one study per start\n"
        "  --episodes S          episodes per point (100; the greedy from the best start runs 1)\n"
        "  --seed K              episode k's generator is seeded from (K, k) by SplitMix64 (1)\n"
        "  --policy RUN_DIR      add a trained run (repeatable)\n"
        "  --no-greedy           leave the greedy baseline out\n"
        "  --nu -25 --alpha 5 --eta 10 [--alpha-plus 10*alpha] [--phi 10]   reward parameters\n"
        "  --json out.json       the curves, knees and settings\n"
        "  --csv out.csv         one line per method, start and N\n"
        "  --table FILE          every point as a comparison table in the paper's layout (best in bold):\n"
        "                        .md, .tex or .csv (with the per-episode spread)\n"
        "  The outputs are committed together; - names the standard output (--table -: Markdown),\n"
        "  and the summary printed otherwise then goes to the standard error.\n");
}

int StudyCommand::run(const QStringList &args)
{
    QTextStream out(stdout);
    QTextStream err(stderr);
    if (args.contains(QLatin1String("--help")) || args.contains(QLatin1String("-h"))) {
        out << usage();
        return 0;
    }
    try {
        PatrolCountStudyConfig config;
        config.scenario.start = StartMode::Best;
        QString cellsPath, jsonPath, csvPath, tablePath;
        std::vector<StartMode> starts{StartMode::Best};
        QStringList runs;
        bool greedy = true;
        for (int k = 0; k < args.size(); ++k) {
            const QString a = args[k];
            if (a == QLatin1String("--agents")) {
                const QString v = EvaluateCommand::takeValue(args, k);
                config.agentList.clear();
                if (v.contains(QLatin1Char(','))) {
                    for (const QString &part : v.split(QLatin1Char(',')))
                        config.agentList.push_back(EvaluateCommand::toInt(a, part.trimmed(), 1));
                } else {
                    const QStringList parts = v.split(QStringLiteral(".."));
                    if (parts.size() > 2)
                        throw PatrolError(QStringLiteral("--agents: expected MIN..MAX, a list such as 2,5,10, or N, got \"%1\"").arg(v));
                    config.minAgents = EvaluateCommand::toInt(a, parts.first(), 1);
                    config.maxAgents = EvaluateCommand::toInt(a, parts.last(), 1);
                }
            } else if (a == QLatin1String("--init")) {
                starts.clear();
                for (const QString &name : EvaluateCommand::takeValue(args, k).split(QLatin1Char(',')))
                    starts.push_back(startModeFromName(name.trimmed(), a));
            } else if (a == QLatin1String("--table")) {
                tablePath = EvaluateCommand::takeValue(args, k);
                if (!OutputSet::isStandardOutput(tablePath))
                    ComparisonTable::formatForPath(tablePath); // fail before the work
            } else if (a == QLatin1String("--los")) {
                throw PatrolError(QStringLiteral("--los: the greedy always sees L = 6 and a trained run uses its own L"));
            } else if (EvaluateCommand::parseScenarioFlag(args, k, config.scenario)) {
                continue;
            } else if (a == QLatin1String("--cells")) {
                cellsPath = EvaluateCommand::takeValue(args, k);
            } else if (a == QLatin1String("--episodes")) {
                config.episodes = EvaluateCommand::toInt(a, EvaluateCommand::takeValue(args, k), 1);
            } else if (a == QLatin1String("--seed")) {
                config.seed = static_cast<uint64_t>(EvaluateCommand::toInt(a, EvaluateCommand::takeValue(args, k), 0));
            } else if (a == QLatin1String("--policy")) {
                runs << EvaluateCommand::takeValue(args, k);
            } else if (a == QLatin1String("--no-greedy")) {
                greedy = false;
            } else if (a == QLatin1String("--json")) {
                jsonPath = EvaluateCommand::takeValue(args, k);
            } else if (a == QLatin1String("--csv")) {
                csvPath = EvaluateCommand::takeValue(args, k);
            } else {
                throw PatrolError(QStringLiteral("%1: unknown option (see patrol study --help)").arg(a));
            }
        }
        if (cellsPath.isEmpty())
            throw PatrolError(QStringLiteral("--cells: the cell table is required"));
        for (StartMode start : starts) {
            config.scenario.start = start;
            config.validate();
        }
        QStringList notes;
        const CellTable cells = CellTable::readJsonl(cellsPath, &notes);
        const PatrolGraph graph(cells, config.scenario.skipEdgesTowardNodeZero);
        std::vector<PatrolCountStudyResult> results;
        for (StartMode start : starts) {
            config.scenario.start = start;
            std::vector<StudyMethod> methods;
            if (greedy)
                methods.push_back(StudyMethod::greedy());
            for (const QString &run : runs)
                methods.push_back(trainedMethod(run));
            if (methods.empty())
                throw PatrolError(QStringLiteral("--no-greedy: name at least one --policy RUN_DIR"));
            results.push_back(PatrolCountStudy::run(graph, config, methods));
        }

        for (const PatrolCountStudyResult &result : results)
            for (const StudyCurve &c : result.curves)
                if (c.points.empty())
                    err << "patrol study: warning: " << c.method << " has no point: its N is not among --agents\n";
        // An output named "-" takes the standard output; the table printed here then goes to stderr.
        const bool standardOutputTaken = OutputSet::isStandardOutput(jsonPath) || OutputSet::isStandardOutput(csvPath) || OutputSet::isStandardOutput(tablePath);
        QTextStream &report = standardOutputTaken ? err : out;
        report << QStringLiteral("Coverage against the number of patrols (%1, seed %2)\n").arg(QFileInfo(cellsPath).fileName()).arg(config.seed);
        report << "| Method | Init | N | Episodes | W3 | W5 | W10 | W20 | Entropy |\n|---|---|---|---|---|---|---|---|---|\n";
        for (const PatrolCountStudyResult &result : results) {
            for (const StudyCurve &c : result.curves) {
                for (const StudyPoint &p : c.points) {
                    QStringList cellsText{c.method, startModeName(result.config.scenario.start), QString::number(p.agents), QString::number(p.episodes)};
                    for (int k = 0; k < 4; ++k) {
                        QString v = p.w[k] ? QString::number(*p.w[k], 'f', 3) : QStringLiteral("n/a");
                        if (c.knee[k] && *c.knee[k] == p.agents)
                            v += QLatin1Char('*');
                        cellsText << v;
                    }
                    cellsText << QString::number(p.entropy, 'f', 2);
                    report << "| " << cellsText.join(QStringLiteral(" | ")) << " |\n";
                }
            }
        }
        report << "* knee: the point farthest above the chord from the first to the last N (axes scaled to [0, 1]);\n"
               "  in brackets its distance y' - x' (near 0: a weak knee, the curve is almost straight)\n";
        for (const PatrolCountStudyResult &result : results) {
            for (const StudyCurve &c : result.curves) {
                QStringList knees;
                for (int k = 0; k < 4; ++k)
                    knees << QStringLiteral("W%1 %2").arg(CoverageMetrics::kPsi[k]).arg(c.knee[k] ? QStringLiteral("N = %1 (%2)").arg(*c.knee[k]).arg(c.kneeDistance[k], 0, 'f', 2) : QStringLiteral("none"));
                report << QStringLiteral("knee  %1, %2 start: %3\n").arg(c.method, startModeName(result.config.scenario.start), knees.join(QStringLiteral(", ")));
            }
        }
        OutputSet outputs;
        if (!jsonPath.isEmpty()) {
            QJsonArray studies;
            for (const PatrolCountStudyResult &result : results)
                studies.append(result.toJson());
            const QJsonObject o{{QStringLiteral("cells"), cellsPath}, {QStringLiteral("studies"), studies}};
            outputs.add(jsonPath, QJsonDocument(o).toJson(QJsonDocument::Indented), QStringLiteral("--json %1: cannot write").arg(jsonPath));
        }
        if (!csvPath.isEmpty()) {
            QString csv;
            for (size_t r = 0; r < results.size(); ++r)
                csv += results[r].toCsv(r == 0);
            outputs.add(csvPath, csv.toUtf8(), QStringLiteral("--csv %1: cannot write").arg(csvPath));
        }
        if (!tablePath.isEmpty()) {
            ComparisonTable table;
            for (const PatrolCountStudyResult &result : results)
                result.appendTo(table);
            table.sortPaperOrder();
            const auto format = OutputSet::isStandardOutput(tablePath) ? ComparisonTable::Format::Markdown : ComparisonTable::formatForPath(tablePath);
            outputs.add(tablePath, table.text(format).toUtf8(), QStringLiteral("--table %1: cannot write the comparison table").arg(tablePath));
        }
        out.flush();
        err.flush();
        outputs.commit();
        // Notices only once the command succeeded: a failure stays one line.
        for (const QString &note : notes)
            err << "patrol study: notice: " << note << "\n";
        return 0;
    } catch (const PatrolError &e) {
        err << "patrol study: " << e.message() << "\n";
        return 1;
    }
}

} // namespace patrol::cli
