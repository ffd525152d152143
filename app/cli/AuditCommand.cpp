#include "AuditCommand.h"

#include "CellTable.h"
#include "Feedback.h"
#include "EvaluateCommand.h"
#include "ProgressBar.h"
#include "PatrolError.h"
#include "audit/AreaLayer.h"
#include "audit/AuditMetrics.h"
#include "audit/FeedbackLoop.h"
#include "plan/FeedbackPolicy.h"
#include "env/CoverageMetrics.h"
#include "env/PatrolGraph.h"
#include "eval/EpisodeReplay.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QTextStream>

#include <cstdio>
#include <functional>
#include <optional>
#include <unistd.h>

namespace patrol::cli {

QString AuditCommand::usage()
{
    return QStringLiteral(
        "Usage: patrol audit --cells cells.jsonl --runs runs.json [--runs other.json ...] [options]\n"
        "  --runs FILE             recorded episodes of one policy (patrol evaluate --runs); one column each, in order\n"
        "  --areas FILE            a polygon layer of neighbourhoods or beats (any GDAL vector file)\n"
        "  --area-field NAME       with --areas: the field that names each area\n"
        "  --weight-field NAME     with --areas: the numeric field to weigh areas by (e.g. population)\n"
        "  --areas-layer NAME      with --areas: this layer instead of the first polygon layer\n"
        "  --crs EPSG:N            with --areas: the grid's working CRS (default: the UTM zone of the areas' centre)\n"
        "  --cell S                with --areas: the grid's cell size in metres (50)\n"
        "  --feedback-rounds R     simulate R rounds of the feedback loop (Ensign et al. 2018)\n"
        "  --feedback-policy greedy|planner   the policy that re-plans each round on the estimated map (greedy);\n"
        "                          planner: the planner's walks with the most estimated crime in the Top 20 % cells\n"
        "  --feedback-seed K       seed of the feedback loop's crimes and draws (1)\n"
        "  --json audit.json       {\"policies\": [...]}, one object per --runs file\n"
        "  --table md|csv|latex    layout of the printed table (md)\n");
}

namespace {

QString auditNumber(double v)
{
    return QString::number(v, 'f', 3);
}

QString auditNumber(const std::optional<double> &v)
{
    return v ? auditNumber(*v) : QStringLiteral("n/a");
}

struct AuditTableRow
{
    QString label;
    std::function<QString(const PolicyAudit &)> value;
};

std::vector<AuditTableRow> auditTableRows(const std::vector<PolicyAudit> &audits)
{
    std::vector<AuditTableRow> rows{
        {QStringLiteral("Episodes"), [](const PolicyAudit &a) { return QString::number(a.episodes); }},
        {QStringLiteral("Gini"), [](const PolicyAudit &a) { return auditNumber(a.gini); }},
        {QStringLiteral("Gini (generalised)"), [](const PolicyAudit &a) { return auditNumber(a.giniGeneralised); }},
        {QStringLiteral("Dissimilarity"), [](const PolicyAudit &a) { return auditNumber(a.dissimilarity); }},
        {QStringLiteral("Dosage max"), [](const PolicyAudit &a) { return auditNumber(a.dosageMax); }},
        {QStringLiteral("Dosage median"), [](const PolicyAudit &a) { return auditNumber(a.dosageMedian); }},
        {QStringLiteral("Top 3 % time share"), [](const PolicyAudit &a) { return auditNumber(a.topTimeShare); }},
        {QStringLiteral("Top 3 % crime share"), [](const PolicyAudit &a) { return auditNumber(a.topCrimeShare); }},
        {QStringLiteral("Unwatched crime"), [](const PolicyAudit &a) { return auditNumber(a.unwatchedCrime); }},
        {QStringLiteral("Unwatched crime per episode"), [](const PolicyAudit &a) { return auditNumber(a.unwatchedCrimePerEpisode); }},
        {QStringLiteral("Exposure max"), [](const PolicyAudit &a) { return auditNumber(a.exposureMax); }},
        {QStringLiteral("Exposure cell"), [](const PolicyAudit &a) { return QString::number(a.exposureNode); }},
        {QStringLiteral("Positional predictability"), [](const PolicyAudit &a) { return auditNumber(a.positionalPredictability); }},
        {QStringLiteral("Route overlap"), [](const PolicyAudit &a) { return auditNumber(a.routeOverlap); }},
        {QStringLiteral("Entropy rate"), [](const PolicyAudit &a) { return auditNumber(a.entropyRate); }},
        {QStringLiteral("Return-time entropy"), [](const PolicyAudit &a) { return auditNumber(a.returnTimeEntropy); }},
        {QStringLiteral("Entropy"), [](const PolicyAudit &a) { return auditNumber(a.entropy); }},
        {QStringLiteral("Entropy / ln |C|"), [](const PolicyAudit &a) { return auditNumber(a.entropyNormalised); }},
    };
    if (!audits.empty() && !audits.front().areas.empty()) {
        const auto areaValue = [](size_t k, const std::function<QString(const AreaShare &)> &f) {
            return [k, f](const PolicyAudit &a) { return k < a.areas.size() ? f(a.areas[k]) : QStringLiteral("n/a"); };
        };
        for (size_t k = 0; k < audits.front().areas.size(); ++k) {
            const QString name = audits.front().areas[k].name;
            rows.push_back({QStringLiteral("%1: patrol share").arg(name), areaValue(k, [](const AreaShare &s) { return auditNumber(s.patrolShare); })});
            rows.push_back({QStringLiteral("%1: crime share").arg(name), areaValue(k, [](const AreaShare &s) { return auditNumber(s.crimeShare); })});
            rows.push_back({QStringLiteral("%1: weight share").arg(name), areaValue(k, [](const AreaShare &s) { return auditNumber(s.weightShare); })});
            rows.push_back({QStringLiteral("%1: exposure ratio").arg(name), areaValue(k, [](const AreaShare &s) { return auditNumber(s.exposureRatio); })});
        }
        const auto flagged = [](bool highest) {
            return [highest](const PolicyAudit &a) {
                for (const AreaShare &s : a.areas)
                    if (highest ? s.highest : s.lowest)
                        return s.name;
                return QStringLiteral("n/a");
            };
        };
        rows.push_back({QStringLiteral("Highest exposure ratio"), flagged(true)});
        rows.push_back({QStringLiteral("Lowest exposure ratio"), flagged(false)});
    }
    if (!audits.empty() && audits.front().feedback) {
        const int r = audits.front().feedback->settings.rounds;
        rows.push_back({QStringLiteral("Feedback drift after %1 rounds").arg(r),
                        [](const PolicyAudit &a) { return a.feedback ? auditNumber(a.feedback->finalDrift()) : QStringLiteral("n/a"); }});
        rows.push_back({QStringLiteral("Feedback drift after %1 rounds, corrected").arg(r),
                        [](const PolicyAudit &a) { return a.feedback ? auditNumber(a.feedback->finalDriftCorrected()) : QStringLiteral("n/a"); }});
    }
    return rows;
}

// The runs file's policy ("greedy", "random", "trained"); with its start mode when two files share
// it, and with the file's name when that is not enough either.
QString auditColumnName(const std::vector<EpisodeReplay::RunsFile> &files, size_t index)
{
    const auto base = [](const EpisodeReplay::RunsFile &f) { return f.policy.isEmpty() ? QFileInfo(f.path).completeBaseName() : f.policy; };
    const auto withStart = [&](const EpisodeReplay::RunsFile &f) { return QStringLiteral("%1, %2 start").arg(base(f), startModeName(f.scenario.start)); };
    const auto count = [&](const std::function<QString(const EpisodeReplay::RunsFile &)> &label, const QString &value) {
        int n = 0;
        for (const auto &f : files)
            n += label(f) == value ? 1 : 0;
        return n;
    };
    const EpisodeReplay::RunsFile &file = files[index];
    if (count(base, base(file)) == 1)
        return base(file);
    if (count(withStart, withStart(file)) == 1)
        return withStart(file);
    return QStringLiteral("%1 (%2)").arg(withStart(file), QFileInfo(file.path).completeBaseName());
}

} // namespace

QString AuditCommand::formatTable(const std::vector<PolicyAudit> &audits, const QString &format)
{
    QStringList header{QStringLiteral("Metric")};
    for (const PolicyAudit &a : audits)
        header << a.name;
    std::vector<QStringList> body;
    for (const AuditTableRow &row : auditTableRows(audits)) {
        QStringList cells{row.label};
        for (const PolicyAudit &a : audits)
            cells << row.value(a);
        body.push_back(cells);
    }
    QString text;
    if (format == QLatin1String("csv")) {
        const auto quote = [](QStringList cells) {
            for (QString &c : cells)
                if (c.contains(QLatin1Char(',')) || c.contains(QLatin1Char('"')))
                    c = QLatin1Char('"') + QString(c).replace(QLatin1Char('"'), QStringLiteral("\"\"")) + QLatin1Char('"');
            return cells.join(QLatin1Char(','));
        };
        text += quote(header) + QLatin1Char('\n');
        for (const QStringList &cells : body)
            text += quote(cells) + QLatin1Char('\n');
    } else if (format == QLatin1String("latex")) {
        const auto escape = [](QStringList cells) {
            for (QString &c : cells)
                c.replace(QLatin1Char('%'), QStringLiteral("\\%")).replace(QLatin1Char('_'), QStringLiteral("\\_")).replace(QLatin1Char('&'), QStringLiteral("\\&"));
            return cells.join(QStringLiteral(" & "));
        };
        text += escape(header) + QStringLiteral(" \\\\\n\\hline\n");
        for (const QStringList &cells : body)
            text += escape(cells) + QStringLiteral(" \\\\\n");
    } else if (format == QLatin1String("md")) {
        text += QStringLiteral("| ") + header.join(QStringLiteral(" | ")) + QStringLiteral(" |\n|");
        for (qsizetype k = 0; k < header.size(); ++k)
            text += k == 0 ? QStringLiteral("---|") : QStringLiteral("---:|");
        text += QLatin1Char('\n');
        for (QStringList cells : body) {
            for (QString &c : cells)
                c.replace(QLatin1Char('|'), QStringLiteral("\\|")); // "ln |C|" must not split the row
            text += QStringLiteral("| ") + cells.join(QStringLiteral(" | ")) + QStringLiteral(" |\n");
        }
    } else {
        throw PatrolError(QStringLiteral("--table: expected md, csv or latex, got \"%1\"").arg(format));
    }
    return text;
}

int AuditCommand::run(const QStringList &args)
{
    QTextStream out(stdout);
    QTextStream err(stderr);
    if (args.contains(QLatin1String("--help")) || args.contains(QLatin1String("-h"))) {
        out << usage();
        return 0;
    }
    try {
        QString cellsPath, areasPath, areaField, weightField, areasLayer, crs, jsonPath, table = QStringLiteral("md");
        QStringList runsPaths;
        double cellSize = 50.0;
        FeedbackSettings feedbackSettings;
        feedbackSettings.rounds = 0;
        for (int k = 0; k < args.size(); ++k) {
            const QString a = args[k];
            if (a == QLatin1String("--cells"))
                cellsPath = EvaluateCommand::takeValue(args, k);
            else if (a == QLatin1String("--runs"))
                runsPaths << EvaluateCommand::takeValue(args, k);
            else if (a == QLatin1String("--areas"))
                areasPath = EvaluateCommand::takeValue(args, k);
            else if (a == QLatin1String("--area-field"))
                areaField = EvaluateCommand::takeValue(args, k);
            else if (a == QLatin1String("--weight-field"))
                weightField = EvaluateCommand::takeValue(args, k);
            else if (a == QLatin1String("--areas-layer"))
                areasLayer = EvaluateCommand::takeValue(args, k);
            else if (a == QLatin1String("--crs"))
                crs = EvaluateCommand::takeValue(args, k);
            else if (a == QLatin1String("--cell"))
                cellSize = EvaluateCommand::toNumber(a, EvaluateCommand::takeValue(args, k));
            else if (a == QLatin1String("--feedback-rounds"))
                feedbackSettings.rounds = EvaluateCommand::toInt(a, EvaluateCommand::takeValue(args, k), 1);
            else if (a == QLatin1String("--feedback-policy"))
                feedbackSettings.policy = EvaluateCommand::takeValue(args, k);
            else if (a == QLatin1String("--feedback-seed"))
                feedbackSettings.seed = static_cast<uint64_t>(EvaluateCommand::toInt(a, EvaluateCommand::takeValue(args, k), 0));
            else if (a == QLatin1String("--json"))
                jsonPath = EvaluateCommand::takeValue(args, k);
            else if (a == QLatin1String("--table"))
                table = EvaluateCommand::takeValue(args, k);
            else
                throw PatrolError(QStringLiteral("%1: unknown option (see patrol audit --help)").arg(a));
        }
        if (cellsPath.isEmpty())
            throw PatrolError(QStringLiteral("--cells: the cell table is required"));
        if (runsPaths.isEmpty())
            throw PatrolError(QStringLiteral("--runs: at least one runs file (patrol evaluate --runs) is required"));
        if (table != QLatin1String("md") && table != QLatin1String("csv") && table != QLatin1String("latex"))
            throw PatrolError(QStringLiteral("--table: expected md, csv or latex, got \"%1\"").arg(table));
        if (!areasPath.isEmpty() && (areaField.isEmpty() || weightField.isEmpty()))
            throw PatrolError(QStringLiteral("--areas %1: name the fields with --area-field NAME and --weight-field FIELD").arg(areasPath));
        if (areasPath.isEmpty() && (!areaField.isEmpty() || !weightField.isEmpty() || !areasLayer.isEmpty() || !crs.isEmpty()))
            throw PatrolError(QStringLiteral("--area-field, --weight-field, --areas-layer and --crs need --areas FILE"));
        FeedbackPolicy::checkName(feedbackSettings.policy);
        if (feedbackSettings.rounds == 0 && (args.contains(QLatin1String("--feedback-policy")) || args.contains(QLatin1String("--feedback-seed"))))
            throw PatrolError(QStringLiteral("--feedback-policy and --feedback-seed need --feedback-rounds R"));
        int epsg = 0;
        if (!crs.isEmpty()) {
            bool ok = false;
            epsg = crs.startsWith(QLatin1String("EPSG:"), Qt::CaseInsensitive) ? crs.mid(5).toInt(&ok) : 0;
            if (!ok || epsg <= 0)
                throw PatrolError(QStringLiteral("--crs: expected EPSG:N (the grid's WGS 84 / UTM zone, e.g. EPSG:32612), got \"%1\"").arg(crs));
        }

        const CellTable cells = CellTable::readJsonl(cellsPath);
        std::optional<AreaLayer> areas;
        if (!areasPath.isEmpty())
            areas = AreaLayer::read(areasPath, areaField, weightField, cells, epsg, cellSize, areasLayer);

        std::vector<EpisodeReplay::RunsFile> files;
        for (const QString &path : runsPaths)
            files.push_back(EpisodeReplay::readRunsJson(path));
        std::vector<PolicyAudit> audits;
        for (size_t f = 0; f < files.size(); ++f) {
            EpisodeReplay::RunsFile &file = files[f];
            const PatrolGraph graph(cells, file.scenario.skipEdgesTowardNodeZero);
            for (size_t k = 0; k < file.episodes.size(); ++k) {
                EpisodeRun &run = file.episodes[k];
                try {
                    EpisodeReplay::checkRun(graph, file.scenario, run, file.routes, QStringLiteral("episodes[%1]").arg(k));
                } catch (const PatrolError &e) {
                    throw PatrolError(QStringLiteral("--runs %1 does not match --cells %2 (M = %3, |C| = %4): %5")
                                          .arg(file.path, cellsPath)
                                          .arg(graph.nodeCount())
                                          .arg(graph.zoneNodeCount())
                                          .arg(e.message()));
                }
                if (run.visited.empty())
                    run.visited = CoverageMetrics::visitedNodes(run.routes, graph.nodeCount());
            }
            if (file.episodes.empty())
                throw PatrolError(QStringLiteral("--runs %1: field \"episodes\": the file records no episode").arg(file.path));
            const QString name = auditColumnName(files, f);
            PolicyAudit audit = AuditMetrics::compute(graph, file.episodes, file.scenario, file.routes, file.deterministicSingleRun, name);
            if (areas)
                audit.areas = areas->shares(audit.patrolShare, audit.crimeShare, graph.zoneNodes());
            if (feedbackSettings.rounds > 0) {
                const PlannedShift first{{file.episodes.front()}, file.routes};
                Feedback progress;
                ProgressBar bar(isatty(fileno(stderr)) != 0, "feedback loop");
                progress.setProgressCallback([&bar](double p) { bar.draw(p); });
                audit.feedback = FeedbackLoop::run(cells, file.scenario.skipEdgesTowardNodeZero,
                                                   FeedbackPolicy::planner(feedbackSettings.policy, file.scenario, file.routes), feedbackSettings, &first,
                                                   &progress);
            }
            audits.push_back(std::move(audit));
        }

        out << formatTable(audits, table);
        if (!jsonPath.isEmpty()) {
            QJsonArray policies;
            for (const PolicyAudit &a : audits)
                policies.append(a.toJson());
            writeJsonFile(QStringLiteral("--json"), jsonPath, QJsonObject{{QStringLiteral("policies"), policies}});
        }
        return 0;
    } catch (const PatrolError &e) {
        err << "patrol audit: " << e.message() << "\n";
        return 1;
    }
}

} // namespace patrol::cli
